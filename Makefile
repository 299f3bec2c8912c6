# Builds and installs the C libraries of respect.
#
#   make                       # target/release/librespect.{a,so} (+ librespect.so.0 link)
#   make install PREFIX=/usr/local [DESTDIR=/tmp/stage] [LIBDIR=lib]
#   make uninstall PREFIX=...
#
# Installs lib/librespect.a, lib/librespect.so.$(VERSION) with the links
# librespect.so.$(MAJOR) (the SONAME) and librespect.so, include/respect.h,
# include/respect.f90 (Fortran interfaces) and lib/pkgconfig/respect.pc.
PREFIX ?= /usr/local
DESTDIR ?=
LIBDIR ?= lib
CARGO ?= cargo
VERSION := $(shell sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)
MAJOR := $(firstword $(subst ., ,$(VERSION)))
BUILD := $(or $(CARGO_TARGET_DIR),target)/release

.PHONY: all lib install uninstall

all: lib

lib:
	$(CARGO) build --release -p respect-capi --lib
	ln -sf librespect.so $(BUILD)/librespect.so.$(MAJOR)

install: lib
	install -d $(DESTDIR)$(PREFIX)/$(LIBDIR)/pkgconfig $(DESTDIR)$(PREFIX)/include
	install -m 644 $(BUILD)/librespect.a $(DESTDIR)$(PREFIX)/$(LIBDIR)/librespect.a
	install -m 755 $(BUILD)/librespect.so $(DESTDIR)$(PREFIX)/$(LIBDIR)/librespect.so.$(VERSION)
	ln -sf librespect.so.$(VERSION) $(DESTDIR)$(PREFIX)/$(LIBDIR)/librespect.so.$(MAJOR)
	ln -sf librespect.so.$(MAJOR) $(DESTDIR)$(PREFIX)/$(LIBDIR)/librespect.so
	install -m 644 include/respect.h $(DESTDIR)$(PREFIX)/include/respect.h
	if [ -f fortran/respect.f90 ]; then install -m 644 fortran/respect.f90 $(DESTDIR)$(PREFIX)/include/respect.f90; fi
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' -e 's|@VERSION@|$(VERSION)|' \
	  pkgconfig/respect.pc.in > $(DESTDIR)$(PREFIX)/$(LIBDIR)/pkgconfig/respect.pc

uninstall:
	rm -f $(DESTDIR)$(PREFIX)/$(LIBDIR)/librespect.a \
	  $(DESTDIR)$(PREFIX)/$(LIBDIR)/librespect.so \
	  $(DESTDIR)$(PREFIX)/$(LIBDIR)/librespect.so.$(MAJOR) \
	  $(DESTDIR)$(PREFIX)/$(LIBDIR)/librespect.so.$(VERSION) \
	  $(DESTDIR)$(PREFIX)/$(LIBDIR)/pkgconfig/respect.pc \
	  $(DESTDIR)$(PREFIX)/include/respect.h $(DESTDIR)$(PREFIX)/include/respect.f90
