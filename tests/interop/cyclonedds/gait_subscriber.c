/* A gaitdds consumer built on Eclipse Cyclone DDS instead of Fast DDS: the
 * topic types come from Cyclone's own idlc run on idl/gaitdds.idl, nothing of
 * gaitdds is linked. It subscribes to gait/phase and gait/mode, writes every
 * sample it takes to one CSV per topic and prints how many it got.
 *
 * Usage: gait_subscriber DOMAIN_ID SECONDS PHASE_CSV MODE_CSV
 * Exit 0 when both topics delivered at least one ESTIMATE_VALID sample,
 * 1 when not, 2 on bad arguments or a DDS error. */
#include <dds/dds.h>
#include <inttypes.h>
#include <stdio.h>

#include "cyclone_common.h"
#include "gaitdds.h"

typedef struct {
  unsigned long samples;
  unsigned long valid;
} TopicCount;

static dds_entity_t make_reader(dds_entity_t participant, const dds_topic_descriptor_t* type, const char* name) {
  const dds_entity_t topic = dds_create_topic(participant, type, name, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "gait_subscriber: topic %s: %s\n", name, dds_strretcode(topic));
    return topic;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 256);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) fprintf(stderr, "gait_subscriber: reader %s: %s\n", name, dds_strretcode(reader));
  return reader;
}

typedef void (*WriteRow)(FILE* csv, const void* sample, TopicCount* count);

static void write_phase(FILE* csv, const void* sample, TopicCount* count) {
  const gaitdds_msg_GaitPhaseEstimate* e = sample;
  fprintf(csv, "%s,%" PRIu32 ",%d,%d,%.9g,%.9g\n", e->device_id, e->source_seq, (int)e->status,
          e->status == gaitdds_msg_ESTIMATE_VALID, e->phase_percent, e->slope_deg);
  count->valid += e->status == gaitdds_msg_ESTIMATE_VALID;
}

static void write_mode(FILE* csv, const void* sample, TopicCount* count) {
  const gaitdds_msg_ModeEstimate* e = sample;
  fprintf(csv, "%s,%" PRIu32 ",%d,%d,%d,%.9g,%.9g,%.9g\n", e->device_id, e->source_seq, (int)e->status,
          e->status == gaitdds_msg_ESTIMATE_VALID, (int)e->mode, e->probabilities[0], e->probabilities[1],
          e->probabilities[2]);
  count->valid += e->status == gaitdds_msg_ESTIMATE_VALID;
}

typedef struct {
  WriteRow write_row;
  FILE* csv;
  TopicCount* count;
} TopicOutput;

static void on_estimate(const void* sample, void* context) {
  TopicOutput* out = context;
  out->count->samples++;
  out->write_row(out->csv, sample, out->count);
}

/* Takes everything the reader holds, one CSV row a sample. */
static void take_all(dds_entity_t reader, WriteRow write_row, FILE* csv, TopicCount* count) {
  TopicOutput out = {write_row, csv, count};
  take_each(reader, on_estimate, &out);
}

static FILE* open_csv(const char* path, const char* header) {
  FILE* csv = fopen(path, "w");
  if (csv == NULL) {
    fprintf(stderr, "gait_subscriber: cannot write %s\n", path);
    return NULL;
  }
  fprintf(csv, "%s\n", header);
  return csv;
}

int main(int argc, char** argv) {
  long domain_id = 0;
  long seconds = 0;
  if (argc != 5 || !parse_long(argv[1], 0, 232, &domain_id) || !parse_long(argv[2], 1, 3600, &seconds)) {
    fprintf(stderr, "usage: gait_subscriber DOMAIN_ID(0-232) SECONDS(1-3600) PHASE_CSV MODE_CSV\n");
    return 2;
  }
  FILE* phase_csv = open_csv(argv[3], "device_id,source_seq,status,valid,phase_percent,slope_deg");
  FILE* mode_csv = open_csv(argv[4], "device_id,source_seq,status,valid,mode,p_level,p_ascent,p_descent");
  if (phase_csv == NULL || mode_csv == NULL) return 2;

  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain_id, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "gait_subscriber: participant: %s\n", dds_strretcode(participant));
    return 2;
  }
  const dds_entity_t phase_reader = make_reader(participant, &gaitdds_msg_GaitPhaseEstimate_desc, "gait/phase");
  const dds_entity_t mode_reader = make_reader(participant, &gaitdds_msg_ModeEstimate_desc, "gait/mode");
  if (phase_reader < 0 || mode_reader < 0) return 2;

  const dds_entity_t waitset = dds_create_waitset(participant);
  dds_set_status_mask(phase_reader, DDS_DATA_AVAILABLE_STATUS);
  dds_set_status_mask(mode_reader, DDS_DATA_AVAILABLE_STATUS);
  dds_waitset_attach(waitset, phase_reader, phase_reader);
  dds_waitset_attach(waitset, mode_reader, mode_reader);
  printf("gait_subscriber: Cyclone DDS on domain %ld, reading gait/phase and gait/mode for %ld s\n", domain_id,
         seconds);
  fflush(stdout);

  TopicCount phase = {0, 0};
  TopicCount mode = {0, 0};
  const dds_time_t end = dds_time() + DDS_SECS(seconds);
  while (dds_time() < end) {
    dds_waitset_wait_until(waitset, NULL, 0, dds_time() + DDS_MSECS(100));
    take_all(phase_reader, write_phase, phase_csv, &phase);
    take_all(mode_reader, write_mode, mode_csv, &mode);
  }
  dds_delete(participant);
  fclose(phase_csv);
  fclose(mode_csv);
  printf("gait_subscriber: gait/phase %lu samples (%lu valid), gait/mode %lu samples (%lu valid)\n", phase.samples,
         phase.valid, mode.samples, mode.valid);
  return phase.valid > 0 && mode.valid > 0 ? 0 : 1;
}
