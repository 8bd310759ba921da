<?xml version="1.0" encoding="UTF-8" ?>
<!--
  gaitdds QoS and transport profiles for Fast DDS 2.9 (docs/qos.md explains every value).
  Loaded by every gaitdds service: explicitly with dds.profiles_file in its YAML config,
  or through FASTRTPS_DEFAULT_PROFILES_FILE.

  One sample period is 5 ms (200 Hz). Deadlines are two periods (10 ms): a late or
  missing estimate is seen within two periods. Liveliness leases are 100 ms, so a dead
  process or a cut link is detected within 100 ms even when no deadline is set.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>

    <!-- UDP only, also between processes on one host, and no data sharing (below):
         after a process was killed, Fast DDS 2.9.1's shared-memory port it left behind
         kept its restarted successor from receiving anything for > 9 s (docs/qos.md). -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>gaitdds_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Every writer and reader takes up to 512 instances (devices, or services on gait/status):
         Fast DDS's default of 10 silently drops the samples of an eleventh device. -->
    <!-- Participants: a dead host is dropped after 1 s instead of the 20 s default. -->
    <participant profile_name="gaitdds_participant" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>gaitdds_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>1</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- The default participant with DDS Security (docs/security.md): authentication
         with PKI-DH, access control from signed governance and permissions, AES-GCM-GMAC
         encryption. The services add the six files of their role from dds.security_dir
         (or - -security-dir; deploy/launch.sh - -secure DIR). -->
    <participant profile_name="gaitdds_participant_secure">
      <rtps>
        <propertiesPolicy>
          <properties>
            <property><name>dds.sec.auth.plugin</name><value>builtin.PKI-DH</value></property>
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
        </propertiesPolicy>
        <userTransports><transport_id>gaitdds_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>1</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- The same participant for networks without multicast: it discovers the others
         through a Fast DDS discovery server (fast-discovery-server -i 0, whose GUID prefix
         is the one below) at this address and port. deploy/launch.sh - -discovery-server
         ADDR:PORT writes its own address and port into a copy of this file. -->
    <participant profile_name="gaitdds_participant_discovery_client">
      <rtps>
        <userTransports><transport_id>gaitdds_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <clientAnnouncementPeriod><sec>0</sec><nanosec>250000000</nanosec></clientAnnouncementPeriod>
            <leaseDuration><sec>1</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- gait/imu: sensor bridge → estimator, classifier, recorder. 200 Hz per device.
         Heartbeats every sample period: a datagram lost on the network is repaired 5-10 ms later,
         while its answer can still be on time, instead of after Fast DDS's 3 s default, which held
         every later sample back behind the lost one (docs/reliability.md, lossy networks). -->
    <data_writer profile_name="imu_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>8192</max_samples><max_instances>512</max_instances><max_samples_per_instance>16</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>40000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="imu_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>8192</max_samples><max_instances>512</max_instances><max_samples_per_instance>16</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- gait/imu_history_request and gait/imu_history: a settling estimator or classifier asks the
         bridge for a device's recent samples (docs/reliability.md). Volatile: an answer is for whoever
         asks now, and the asker repeats its request until it settles. A history of up to 4000 samples
         is up to 448 kB: sent asynchronously in fragments, memory as large as the message rather than
         the type's bound, and a lost fragment repaired within 20 ms rather than the 3 s default. -->
    <data_writer profile_name="history_request_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>512</max_instances><max_samples_per_instance>8</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="history_request_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>512</max_instances><max_samples_per_instance>8</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
    <data_writer profile_name="history_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>512</max_samples><max_instances>512</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="history_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>512</max_samples><max_instances>512</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- gait/phase and gait/mode: estimator / classifier → sensor bridge (downlink) and others.
         Reliable so that the recorder and the downlink see every estimate on a healthy link
         (KEEP_LAST: a slow reader never blocks the writer); lifespan 50 ms: an estimate older
         than that is removed before anyone reads it, repaired or not. Heartbeats every 5 ms, as
         gait/imu's. -->
    <data_writer profile_name="estimate_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><max_instances>512</max_instances><max_samples_per_instance>4</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>50000000</nanosec></duration></lifespan>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>40000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="estimate_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><max_instances>512</max_instances><max_samples_per_instance>4</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>50000000</nanosec></duration></lifespan>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>
    <!-- The sensor bridge's gait/phase and gait/mode readers: estimate_reader without a lifespan.
         A reader's lifespan compares the writer's wall clock (the sample's source timestamp) with its
         own, so a companion whose clock is behind the bridge's would have every estimate dropped;
         the bridge judges an answer's age on its own monotonic clock instead (downlink.max_age_ms). -->
    <data_reader profile_name="downlink_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><max_instances>512</max_instances><max_samples_per_instance>4</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- gait/imu_batch, gait/phase_batch, gait/mode_batch: a bridge with many devices sends the
         samples it received together in one message, and the estimator and the classifier answer
         in one (docs/topics.md#batches). The QoS of imu_writer / estimate_writer / downlink_reader,
         per topic rather than per device (the topics are keyless: the devices are inside): the
         same depth in batches, deadline, lifespan of the answers, liveliness and heartbeats. A
         batch holds up to 256 samples (41 kB): memory as large as each message, not the bound. -->
    <data_writer profile_name="imu_batch_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>16</max_samples><max_instances>1</max_instances><max_samples_per_instance>16</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>40000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="imu_batch_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>16</max_samples><max_instances>1</max_instances><max_samples_per_instance>16</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="estimate_batch_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos><max_samples>4</max_samples><max_instances>1</max_instances><max_samples_per_instance>4</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>50000000</nanosec></duration></lifespan>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>40000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="downlink_batch_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos><max_samples>4</max_samples><max_instances>1</max_instances><max_samples_per_instance>4</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <!-- gait/imu_bundle, gait/contact_bundle, gait/phase_bundle, gait/mode_bundle: every sample of the per-sample
         streams again, a bundle per 50 ms, for the recorder (docs/topics.md#bundles). Reliable,
         3.2 s of bundles kept for repairs (64 x at most 41 kB), heartbeats every 100 ms; no
         deadline: a bundle comes only while samples do. Synchronous: written by the path's own
         thread right after the sample's own write, once every ten samples. -->
    <data_writer profile_name="bundle_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>1</max_instances><max_samples_per_instance>64</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <!-- The recorder's readers of the bundle topics (or of the batch topics) and the live view's
         of the batch topics: recorder_reader's and live_view_reader's depth, in batches. -->
    <data_reader profile_name="recorder_batch_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="live_view_batch_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
        <resourceLimitsQos><max_samples>32</max_samples><max_instances>1</max_instances><max_samples_per_instance>32</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- gait/contact and gait/mode_label: for labelling and recording, not for control. -->
    <data_writer profile_name="label_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>32768</max_samples><max_instances>512</max_instances><max_samples_per_instance>64</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="label_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>32768</max_samples><max_instances>512</max_instances><max_samples_per_instance>64</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- gait/calibration and gait/status: late joiners get the newest value per key. A lost
         calibration is repaired within 100 ms, not the 3 s default heartbeat: until it arrives the
         classifier cannot answer that device. -->
    <data_writer profile_name="latched_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>512</max_samples><max_instances>512</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="latched_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>512</max_samples><max_instances>512</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- The recorder loses nothing it was able to receive: reliable, deep history. -->
    <data_reader profile_name="recorder_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>1024000</max_samples><max_instances>512</max_instances><max_samples_per_instance>2000</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
    <!-- live_view: what it can show without ever slowing a writer: best effort, a short history
         (a reliable writer does not wait for a best-effort reader). -->
    <data_reader profile_name="live_view_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
        <resourceLimitsQos><max_samples>16384</max_samples><max_instances>512</max_instances><max_samples_per_instance>32</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
    <!-- gait-replay: like imu_writer (heartbeats every 5 ms, so that readers acknowledge at once and
         "as fast as the readers acknowledge" replays thousands of samples per second), with a deeper
         history for its bursts. -->
    <data_writer profile_name="replay_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>32768</max_samples><max_instances>512</max_instances><max_samples_per_instance>64</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>40000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>

    <!-- The same for the latched topics (calibration, status): what was published before the recorder started. -->
    <data_reader profile_name="recorder_latched_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos><max_samples>51200</max_samples><max_instances>512</max_instances><max_samples_per_instance>100</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

  </profiles>
</dds>
