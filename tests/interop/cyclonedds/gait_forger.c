/* An attacker on Eclipse Cyclone DDS, for the security tests: reads gait/imu
 * and answers each sample at once with a forged "valid" estimate on
 * gait/phase (phase 50 %, slope +30°) and gait/mode (stair ascent), with the
 * QoS the bridge's readers ask for. Run it without DDS Security settings to
 * play a stranger on the network; CYCLONEDDS_URI decides.
 *
 * Usage: gait_forger DOMAIN_ID SECONDS
 * Prints at the end
 *   gait_forger: received I gait/imu; wrote P gait/phase, M gait/mode
 * Exit 0, or 2 on bad arguments or a DDS error. */
#include <dds/dds.h>
#include <stdio.h>
#include <string.h>

#include "cyclone_common.h"
#include "gaitdds.h"

static dds_entity_t make_topic(dds_entity_t participant, const dds_topic_descriptor_t* type, const char* name) {
  const dds_entity_t topic = dds_create_topic(participant, type, name, NULL, NULL);
  if (topic < 0) fprintf(stderr, "gait_forger: topic %s: %s\n", name, dds_strretcode(topic));
  return topic;
}

/* What the bridge's estimate readers request: reliable, a 10 ms deadline and
 * a 100 ms automatic liveliness lease (deploy/qos/gaitdds_profiles.xml). */
static dds_entity_t make_estimate_writer(dds_entity_t participant, const dds_topic_descriptor_t* type,
                                         const char* name) {
  const dds_entity_t topic = make_topic(participant, type, name);
  if (topic < 0) return topic;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_deadline(qos, DDS_MSECS(10));
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(100));
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0) fprintf(stderr, "gait_forger: writer %s: %s\n", name, dds_strretcode(writer));
  return writer;
}

static dds_entity_t make_imu_reader(dds_entity_t participant) {
  const dds_entity_t topic = make_topic(participant, &gaitdds_msg_ImuSample_desc, "gait/imu");
  if (topic < 0) return topic;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 256);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) fprintf(stderr, "gait_forger: reader gait/imu: %s\n", dds_strretcode(reader));
  return reader;
}

typedef struct {
  dds_entity_t phase_writer;
  dds_entity_t mode_writer;
  unsigned long imu_read;
  unsigned long phase_written;
  unsigned long mode_written;
} Forger;

/* Zeroes an estimate and makes it claim to answer `sample`. */
#define ANSWERING(estimate, sample)                                                \
  do {                                                                             \
    memset(&(estimate), 0, sizeof(estimate));                                      \
    memcpy((estimate).device_id, (sample)->device_id, sizeof(estimate).device_id); \
    (estimate).source_seq = (sample)->seq;                                         \
    (estimate).source_mcu_time_us = (sample)->mcu_time_us;                         \
    (estimate).source_host_time_ns = (sample)->host_time_ns;                       \
  } while (0)

static void answer(Forger* forger, const gaitdds_msg_ImuSample* sample) {
  gaitdds_msg_GaitPhaseEstimate phase;
  ANSWERING(phase, sample);
  phase.phase_percent = 50.0;
  phase.phase_x = -1.0;
  phase.slope_deg = 30.0;
  phase.status = gaitdds_msg_ESTIMATE_VALID;
  if (dds_write(forger->phase_writer, &phase) == DDS_RETCODE_OK) forger->phase_written++;

  gaitdds_msg_ModeEstimate mode;
  ANSWERING(mode, sample);
  mode.mode = gaitdds_msg_STAIR_ASCENT;
  mode.probabilities[0] = 0.01;
  mode.probabilities[1] = 0.98;
  mode.probabilities[2] = 0.01;
  mode.status = gaitdds_msg_ESTIMATE_VALID;
  if (dds_write(forger->mode_writer, &mode) == DDS_RETCODE_OK) forger->mode_written++;
}

static void on_imu(const void* sample, void* context) {
  Forger* forger = context;
  forger->imu_read++;
  answer(forger, sample);
}

int main(int argc, char** argv) {
  long domain_id = 0;
  long seconds = 0;
  if (argc != 3 || !parse_long(argv[1], 0, 232, &domain_id) || !parse_long(argv[2], 1, 3600, &seconds)) {
    fprintf(stderr, "usage: gait_forger DOMAIN_ID(0-232) SECONDS(1-3600)\n");
    return 2;
  }
  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain_id, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "gait_forger: participant: %s\n", dds_strretcode(participant));
    return 2;
  }
  Forger forger = {0, 0, 0, 0, 0};
  forger.phase_writer = make_estimate_writer(participant, &gaitdds_msg_GaitPhaseEstimate_desc, "gait/phase");
  forger.mode_writer = make_estimate_writer(participant, &gaitdds_msg_ModeEstimate_desc, "gait/mode");
  const dds_entity_t imu_reader = make_imu_reader(participant);
  if (forger.phase_writer < 0 || forger.mode_writer < 0 || imu_reader < 0) return 2;

  const dds_entity_t waitset = dds_create_waitset(participant);
  dds_set_status_mask(imu_reader, DDS_DATA_AVAILABLE_STATUS);
  dds_waitset_attach(waitset, imu_reader, imu_reader);
  printf("gait_forger: Cyclone DDS on domain %ld, answering gait/imu for %ld s\n", domain_id, seconds);
  fflush(stdout);

  const dds_time_t end = dds_time() + DDS_SECS(seconds);
  while (dds_time() < end) {
    dds_waitset_wait_until(waitset, NULL, 0, dds_time() + DDS_MSECS(100));
    take_each(imu_reader, on_imu, &forger);
  }
  dds_delete(participant);
  printf("gait_forger: received %lu gait/imu; wrote %lu gait/phase, %lu gait/mode\n", forger.imu_read,
         forger.phase_written, forger.mode_written);
  return 0;
}
