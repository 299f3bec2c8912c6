# Builds the C examples against an installed respect (pkg-config) when one is
# found, else against the build tree (run `make -C .. lib` first).
#
#   make            # build every example
#   make run        # build and run them
#   make clean
CC ?= cc
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -Werror
ROOT := ..
ifeq ($(shell pkg-config --exists respect 2>/dev/null && echo yes),yes)
  RESPECT_CFLAGS := $(shell pkg-config --cflags respect)
  RESPECT_LIBS := $(shell pkg-config --libs respect)
else
  BUILD := $(or $(CARGO_TARGET_DIR),$(ROOT)/target)/release
  RESPECT_CFLAGS := -I$(ROOT)/include
  RESPECT_LIBS := $(BUILD)/librespect.a -lpthread -ldl -lm
endif
EXAMPLES := $(patsubst %.c,%,$(wildcard *.c))
DATA ?= $(ROOT)/../shared/data/wasp43b

.PHONY: all run clean
all: $(EXAMPLES)

parallel_batch: parallel_batch.c
	$(CC) $(CFLAGS) -fopenmp $(RESPECT_CFLAGS) $< $(RESPECT_LIBS) -lm -o $@

%: %.c
	$(CC) $(CFLAGS) $(RESPECT_CFLAGS) $< $(RESPECT_LIBS) -lm -o $@

run: all
	for e in $(EXAMPLES); do \
	  if [ $$e = resolve_wasp43b ]; then ./$$e $(DATA)/stevenson2017_disk_spectra.csv > /dev/null || exit 1; \
	  else ./$$e > /dev/null || exit 1; fi; echo "$$e: ok"; done

clean:
	rm -f $(EXAMPLES)
