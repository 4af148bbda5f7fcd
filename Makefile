# vsx: a terminal explorer for variable-stiffness actuator dynamics
VERSION = 0.1.0

PREFIX ?= /usr/local
BINDIR ?= $(PREFIX)/bin
MANPREFIX ?= $(PREFIX)/share/man
DATADIR ?= $(PREFIX)/share/vsx
DESTDIR ?=

CC ?= cc
PKG_CONFIG ?= pkg-config
WARN = -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
ifeq ($(WERROR),1)
WARN += -Werror
endif
CFLAGS ?= -O2 -g
ALL_CFLAGS = -std=c11 $(WARN) $(CFLAGS) -D_DEFAULT_SOURCE -Iinclude \
	-DVSX_VERSION='"$(VERSION)"' -DVSX_DATADIR='"$(DATADIR)"' -pthread
CORE_PKGS = fftw3 inih
PC_CFLAGS = $(shell $(PKG_CONFIG) --cflags $(CORE_PKGS) 2>/dev/null)
PC_LIBS = $(shell $(PKG_CONFIG) --libs $(CORE_PKGS) 2>/dev/null)
LDLIBS = $(PC_LIBS) -lm -pthread

B = build
CORE_SRC = $(wildcard src/core/*.c src/plot/*.c src/views/*.c)
CLI_SRC = $(wildcard src/cli/*.c)
TUI_SRC = $(wildcard src/tui/*.c)
CORE_OBJ = $(CORE_SRC:%.c=$(B)/%.o)
CLI_OBJ = $(CLI_SRC:%.c=$(B)/%.o)
TUI_OBJ = $(TUI_SRC:%.c=$(B)/%.o)
UNIT_SRC = $(wildcard tests/unit/test_*.c)
UNIT_BIN = $(UNIT_SRC:tests/unit/%.c=$(B)/tests/%)
ifneq ($(TUI_SRC),)
TUI_PKGS = ncursesw
endif
TUI_CFLAGS = $(if $(TUI_PKGS),$(shell $(PKG_CONFIG) --cflags $(TUI_PKGS) 2>/dev/null))
TUI_LIBS = $(if $(TUI_PKGS),$(shell $(PKG_CONFIG) --libs $(TUI_PKGS) 2>/dev/null))

.PHONY: FORCE all deps test-deps run check unit cli-tests lint-man bench install uninstall clean

all: deps $(B)/vsx

deps:
	@scripts/deps.sh build

test-deps:
	@scripts/deps.sh test

# objects follow the flags too (PREFIX is compiled in)
$(B)/.flags: FORCE
	@mkdir -p $(B)
	@echo '$(ALL_CFLAGS) $(PC_CFLAGS) $(TUI_CFLAGS)' | cmp -s - $@ || \
		echo '$(ALL_CFLAGS) $(PC_CFLAGS) $(TUI_CFLAGS)' > $@

FORCE:

$(B)/%.o: %.c $(wildcard include/vsx/*.h) $(wildcard src/*/*.h) $(B)/.flags
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) $(TUI_CFLAGS) -c -o $@ $<

$(B)/libvsxcore.a: $(CORE_OBJ)
	@mkdir -p $(B)
	rm -f $@
	ar rcs $@ $^

$(B)/vsx: $(CLI_OBJ) $(TUI_OBJ) $(B)/libvsxcore.a
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) $(TUI_OBJ) $(B)/libvsxcore.a $(TUI_LIBS) $(LDLIBS)

$(B)/tests/%: tests/unit/%.c $(B)/libvsxcore.a
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) $(shell $(PKG_CONFIG) --cflags cmocka) -o $@ $< \
		$(B)/libvsxcore.a $(shell $(PKG_CONFIG) --libs cmocka) $(LDLIBS)

run: all
	$(B)/vsx

# the whole suite: unit tests (cmocka), command-line tests, man page lint
check: test-deps all $(UNIT_BIN)
	@B=$(B) scripts/run-tests.sh $(UNIT_BIN)

bench: all
	@scripts/deps.sh bench
	bench/map_vs_numpy.sh $(B)/vsx

install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANPREFIX)/man1 $(DESTDIR)$(DATADIR)/presets
	install -m 755 $(B)/vsx $(DESTDIR)$(BINDIR)/vsx
	install -m 644 man/vsx.1 $(DESTDIR)$(MANPREFIX)/man1/vsx.1
	install -m 644 presets/*.preset $(DESTDIR)$(DATADIR)/presets/

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/vsx $(DESTDIR)$(MANPREFIX)/man1/vsx.1
	rm -f $(DESTDIR)$(DATADIR)/presets/*.preset
	-rmdir $(DESTDIR)$(DATADIR)/presets $(DESTDIR)$(DATADIR)

clean:
	rm -rf $(B)

# the power kernel's sample loops are worth vectorising
$(B)/src/core/power.o: ALL_CFLAGS += -ftree-vectorize -fvect-cost-model=dynamic
