/* Minimal test helpers for the C tests of respect (C99, no dependencies). */
#ifndef RESPECT_CHECK_H
#define RESPECT_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "respect.h"

static int check_failures = 0;
static int check_count = 0;

#define CHECK(cond)                                                            \
  do {                                                                         \
    check_count++;                                                             \
    if (!(cond)) {                                                             \
      check_failures++;                                                        \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                          \
  } while (0)

/* Status equality with the message in the failure report. */
#define CHECK_STATUS(got, want)                                                \
  do {                                                                         \
    respect_status check_got_ = (got);                                         \
    check_count++;                                                             \
    if (check_got_ != (want)) {                                                \
      check_failures++;                                                        \
      fprintf(stderr, "%s:%d: status %d (%s), want %s\n", __FILE__, __LINE__, \
              (int)check_got_, respect_status_message((int)check_got_), #want); \
    }                                                                          \
  } while (0)

/* |got - want| <= rel * |want| */
#define CHECK_REL(got, want, rel)                                              \
  do {                                                                         \
    double check_g_ = (got), check_w_ = (want);                                \
    check_count++;                                                             \
    if (!(fabs(check_g_ - check_w_) <= (rel) * fabs(check_w_))) {              \
      check_failures++;                                                        \
      fprintf(stderr, "%s:%d: %s = %.17g, want %.17g (rel %g)\n", __FILE__,    \
              __LINE__, #got, check_g_, check_w_, (double)(rel));              \
    }                                                                          \
  } while (0)

/* Canary-fill a buffer and check later that it is unchanged. */
#define CANARY 1234.5678
static void fill_canary(double *p, size_t n) {
  size_t i;
  for (i = 0; i < n; i++) p[i] = CANARY;
}
static int untouched(const double *p, size_t n) {
  size_t i;
  for (i = 0; i < n; i++)
    if (p[i] != CANARY) return 0;
  return 1;
}

static int check_report(const char *name) {
  printf("%s: %d checks, %d failed\n", name, check_count, check_failures);
  return check_failures == 0 ? 0 : 1;
}

#endif
