/* Shared by the Cyclone DDS test programs. */
#ifndef GAITDDS_CYCLONE_COMMON_H
#define GAITDDS_CYCLONE_COMMON_H

#include <dds/dds.h>
#include <errno.h>
#include <stdlib.h>

/* A whole number in [min, max]: 1 and *out set, or 0. */
static inline int parse_long(const char* text, long min, long max, long* out) {
  char* end = NULL;
  errno = 0;
  const long value = strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value < min || value > max) return 0;
  *out = value;
  return 1;
}

typedef void (*OnSample)(const void* sample, void* context);

/* Takes everything the reader holds (on Cyclone's loaned buffers) and calls
 * on_sample for each sample with data. */
static inline void take_each(dds_entity_t reader, OnSample on_sample, void* context) {
  enum { kBatch = 64 };
  void* samples[kBatch] = {NULL};
  dds_sample_info_t infos[kBatch];
  int taken;
  while ((taken = dds_take(reader, samples, infos, kBatch, kBatch)) > 0) {
    for (int i = 0; i < taken; ++i) {
      if (infos[i].valid_data) on_sample(samples[i], context);
    }
    dds_return_loan(reader, samples, taken);
    samples[0] = NULL; /* a null first entry asks the next take for a loan again */
  }
}

#endif
