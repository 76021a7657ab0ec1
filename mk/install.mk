# mk/install.mk — ade-sil installed like a Unix tool: GNU install/uninstall
# with PREFIX and DESTDIR, a Debian package, and the check of both.
#
#   make install   [PREFIX=/usr/local] [DESTDIR=]  ade-sil, obc-emu, ade-fw into
#                  $(bindir); the data into $(pkgdatadir) in the installed layout
#                  of hostlib/config/data_dir.h, which the programs find from their
#                  own path (<bindir>/../share/ade-sil), or at $ADE_SIL_DATADIR;
#                  their manual pages (docs/man) into $(man1dir)
#   make uninstall [same variables]  removes what install put there; with a
#                  DESTDIR also the folders it leaves empty, up to DESTDIR
#   make deb       $(DEB_DIR)/ade-sil_<version>_<arch>.deb under /usr
#                  (scripts/make_deb.sh: dpkg-shlibdeps, dpkg-deb under fakeroot)
#   make test-install  tests/install/run_install_tests.sh, part of `make test`
#
# bindir and datadir may be set apart from PREFIX, but then the programs only
# find their data with ADE_SIL_DATADIR=$(pkgdatadir).

PREFIX      ?= /usr/local
prefix      ?= $(PREFIX)
exec_prefix ?= $(prefix)
bindir      ?= $(exec_prefix)/bin
datarootdir ?= $(prefix)/share
datadir     ?= $(datarootdir)
pkgdatadir  ?= $(datadir)/ade-sil
mandir      ?= $(datarootdir)/man
man1dir     ?= $(mandir)/man1
INSTALL         ?= install
INSTALL_PROGRAM ?= $(INSTALL) -m 755
INSTALL_DATA    ?= $(INSTALL) -m 644

# What is installed. Programs: built files, into $(bindir) under their names
# ("=": the fragments that define them are read after this one).
INSTALL_PROGRAMS  = $(ADE_SIL_BIN) $(OBC_BIN) $(ADE_FW_BIN)

# Data: one kind per line of INSTALL_DATA_KINDS. For a kind K,
#   INSTALL_FROM_K   the folder of the tree (or of $(B)) its files are in
#   INSTALL_FILES_K  its files relative to that folder (sub-folders are kept)
#   INSTALL_TO_K     where they go (default $(pkgdatadir)/K)
# Another fragment adds its own kind the same way (a PIL image, FMUs); a
# built file is made by `make install` before it is copied.
INSTALL_DATA_KINDS := rovers scenarios campaigns scripts tools can_db pyreq man pil fmu

INSTALL_FROM_rovers  := sil/rovers
INSTALL_FILES_rovers := $(patsubst sil/rovers/%,%,$(wildcard sil/rovers/*.yaml))

INSTALL_FROM_scenarios  := sil/scenarios
INSTALL_FILES_scenarios := $(patsubst sil/scenarios/%,%,$(sort $(wildcard sil/scenarios/*.yaml \
                             sil/scenarios/*/*.yaml sil/scenarios/terrain/*.pgm sil/scenarios/README.md)))

INSTALL_FROM_campaigns  := sil/campaigns
INSTALL_FILES_campaigns := $(patsubst sil/campaigns/%,%,$(sort $(wildcard sil/campaigns/*.yaml \
                             sil/campaigns/*/*.yaml sil/campaigns/README.md)))

INSTALL_FROM_scripts  := sil/scripts
INSTALL_FILES_scripts := $(patsubst sil/scripts/%,%,$(wildcard sil/scripts/*.yaml))

INSTALL_FROM_tools  := sil/tools
INSTALL_FILES_tools := $(patsubst sil/tools/%,%,$(wildcard sil/tools/*.py))

INSTALL_FROM_can_db  := can_db
INSTALL_FILES_can_db := flight.dbc sil_io.dbc

# The pins of the tools, beside them: an installed virtual environment is made
# from them (README, Installing).
INSTALL_FROM_pyreq  := .
INSTALL_FILES_pyreq := requirements.txt
INSTALL_TO_pyreq     = $(pkgdatadir)/tools

# The PIL image (mk/pil.mk; Cortex-M4F code that QEMU runs, the same for every
# host, so package data: sil/harness/transport/pil_host.c looks for it in
# <pkgdatadir>/pil) and the three FMUs (mk/fmu.mk). Those fragments have the
# rules that build them when missing.
INSTALL_FROM_pil    = $(B)/pil
INSTALL_FILES_pil  := ade_pil.elf
INSTALL_FROM_fmu    = $(FMU_OUT)
INSTALL_FILES_fmu  := plant.fmu ade.fmu rover.fmu

# The manual pages of the three programs (make deb compresses them).
INSTALL_FROM_man  := docs/man
INSTALL_FILES_man := ade-sil.1 obc-emu.1 ade-fw.1
INSTALL_TO_man     = $(man1dir)

# Expanded when a recipe runs, so that kinds added by later fragments count.
install_to    = $(or $(INSTALL_TO_$(1)),$(pkgdatadir)/$(1))
install_srcs  = $(addprefix $(INSTALL_FROM_$(1))/,$(INSTALL_FILES_$(1)))
INSTALL_SRCS  = $(INSTALL_PROGRAMS) $(foreach k,$(INSTALL_DATA_KINDS),$(call install_srcs,$(k)))
INSTALL_DIRS  = $(bindir) $(pkgdatadir) $(foreach k,$(INSTALL_DATA_KINDS),$(call install_to,$(k)))

define install_kind
	@set -e; for f in $(INSTALL_FILES_$(1)); do \
	  $(INSTALL_DATA) -D "$(INSTALL_FROM_$(1))/$$f" "$(DESTDIR)$(call install_to,$(1))/$$f"; done

endef

# Each file, then the sub-folders it was in (if empty), then the kind's folder
# if it is one of ours (under $(pkgdatadir)): nothing else of a shared folder.
define uninstall_kind
	@to="$(DESTDIR)$(call install_to,$(1))"; for f in $(INSTALL_FILES_$(1)); do rm -f "$$to/$$f"; 	  d=$$(dirname "$$f"); while [ "$$d" != . ]; do rmdir "$$to/$$d" 2>/dev/null; d=$$(dirname "$$d"); done; 	done; case "$(call install_to,$(1))" in "$(pkgdatadir)"/*) rmdir "$$to" 2>/dev/null;; esac; true

endef

.PHONY: install uninstall deb test-install
install:
	@$(MAKE) --no-print-directory $(INSTALL_PROGRAMS) $(filter-out $(wildcard $(INSTALL_SRCS)),$(INSTALL_SRCS))
	@$(INSTALL) -d "$(DESTDIR)$(bindir)"
	@for p in $(INSTALL_PROGRAMS); do $(INSTALL_PROGRAM) "$$p" "$(DESTDIR)$(bindir)/$${p##*/}"; done
	$(foreach k,$(INSTALL_DATA_KINDS),$(call install_kind,$(k)))
	@echo "install: $(words $(INSTALL_SRCS)) files into $(DESTDIR)$(bindir) and $(DESTDIR)$(pkgdatadir)"

# A tool run by hand from the installed folder may leave __pycache__ there.
uninstall:
	@rm -rf "$(DESTDIR)$(pkgdatadir)/tools/__pycache__"
	@for p in $(INSTALL_PROGRAMS); do rm -f "$(DESTDIR)$(bindir)/$${p##*/}"; done
	$(foreach k,$(INSTALL_DATA_KINDS),$(call uninstall_kind,$(k)))
	@rmdir "$(DESTDIR)$(pkgdatadir)" 2>/dev/null || true
	@if [ -n "$(DESTDIR)" ]; then for d in $(INSTALL_DIRS); do \
	  while [ -n "$$d" ] && [ "$$d" != / ]; do \
	    rmdir "$(DESTDIR)$$d" 2>/dev/null || [ ! -e "$(DESTDIR)$$d" ] || break; d=$${d%/*}; done; done; fi
	@echo "uninstall: removed from $(DESTDIR)$(bindir) and $(DESTDIR)$(pkgdatadir)"

# The package: a staged `make install` under /usr, then the Debian tooling.
ADE_SIL_VERSION_STR := $(shell sed -n 's/^\#define ADE_SIL_VERSION "\(.*\)"/\1/p' sil/harness/harness.h)
DEB_DIR := $(B)/deb

deb:
	@rm -rf $(DEB_DIR)
	@$(MAKE) --no-print-directory install DESTDIR=$(CURDIR)/$(DEB_DIR)/debian/ade-sil PREFIX=/usr
	@scripts/make_deb.sh $(DEB_DIR) $(ADE_SIL_VERSION_STR)

# Install, run from elsewhere with a cleared environment under strace, the
# package, lintian, uninstall (tests/install/run_install_tests.sh says how).
test-install:
	@MAKE="$(MAKE)" tests/install/run_install_tests.sh $(B)/install-tests $(DEB_DIR)

TEST_TARGETS += test-install
