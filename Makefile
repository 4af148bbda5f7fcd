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
# set by make asan: where the sanitizers write their reports
SAN_LOG =
SAN_OBJ = $(if $(SAN_LOG),$(B)/sanitizer-options.o)
ifneq ($(TUI_SRC),)
TUI_PKGS = ncursesw
endif
TUI_CFLAGS = $(if $(TUI_PKGS),$(shell $(PKG_CONFIG) --cflags $(TUI_PKGS) 2>/dev/null))
TUI_LIBS = $(if $(TUI_PKGS),$(shell $(PKG_CONFIG) --libs $(TUI_PKGS) 2>/dev/null))

.PHONY: FORCE all deps test-deps run check unit cli-tests lint-man bench install uninstall clean \
	asan valgrind fuzz fuzz-bins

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

$(B)/vsx: $(CLI_OBJ) $(TUI_OBJ) $(B)/libvsxcore.a $(SAN_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) $(TUI_OBJ) $(SAN_OBJ) $(B)/libvsxcore.a $(TUI_LIBS) $(LDLIBS)

$(B)/tests/%: tests/unit/%.c tests/unit/check.h $(B)/libvsxcore.a $(SAN_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) $(shell $(PKG_CONFIG) --cflags cmocka) -o $@ $< $(SAN_OBJ) \
		$(B)/libvsxcore.a $(shell $(PKG_CONFIG) --libs cmocka) $(LDLIBS)

run: all
	$(B)/vsx

# the whole suite: unit tests (cmocka), command-line and explorer tests,
# man page lint, FUZZ_TIME seconds of fuzzing per harness (0: none)
FUZZ_TIME = 5
check: test-deps all $(UNIT_BIN)
	@B=$(B) FUZZ_TIME=$(FUZZ_TIME) SANITIZER_LOG_DIR=$(SAN_LOG) scripts/run-tests.sh $(UNIT_BIN)

# the same suite built with ASan and UBSan in $(B)-asan (no fuzzing: the
# harnesses have the sanitizers already); every sanitizer report goes to
# a file in $(B)-asan/sanitizer-logs, also from the explorer's tests, and
# any such file fails the run
SAN_FLAGS = -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
ASAN_B = $(B)-asan
asan: test-deps
	@rm -rf $(ASAN_B)/sanitizer-logs
	@$(MAKE) --no-print-directory B=$(ASAN_B) SAN_LOG=$(abspath $(ASAN_B))/sanitizer-logs \
		CFLAGS='-O1 -g $(SAN_FLAGS)' LDFLAGS='$(SAN_FLAGS)' WERROR= FUZZ_TIME=0 check

# with SAN_LOG set: the sanitizers' default options, compiled into vsx and
# the unit tests (the explorer's tests run vsx with a cleared environment)
$(B)/sanitizer-options.c: FORCE
	@mkdir -p $(B) $(SAN_LOG)
	@printf '%s\n' 'const char *__asan_default_options(void);' \
		'const char *__ubsan_default_options(void);' \
		'const char *__asan_default_options(void) { return "log_path=$(SAN_LOG)/asan:detect_leaks=1"; }' \
		'const char *__ubsan_default_options(void) { return "log_path=$(SAN_LOG)/ubsan:print_stacktrace=1:halt_on_error=1"; }' \
		'const char *__lsan_default_options(void);' \
		'const char *__lsan_default_options(void) { return "print_suppressions=0"; }' \
		'const char *__lsan_default_suppressions(void);' \
		'/* ncurses: a failed newterm() leaks its pre-screen data */' \
		'const char *__lsan_default_suppressions(void) { return "leak:new_prescr\n"; }' >$@.new
	@cmp -s $@.new $@ && rm -f $@.new || mv -f $@.new $@
$(B)/sanitizer-options.o: $(B)/sanitizer-options.c
	$(CC) $(ALL_CFLAGS) -c -o $@ $<

# the command-line tests with every vsx call under valgrind (memcheck),
# the build in $(B): no error, no leak, nothing still reachable at exit;
# VALGRIND_EVERY=N: only the first and every Nth call of each script
VALGRIND_EVERY = 1
valgrind: test-deps all
	@B=$(B) VALGRIND_EVERY=$(VALGRIND_EVERY) sh scripts/valgrind-tests.sh $(B)/vsx

# libFuzzer harnesses (clang) in $(B)-fuzz, FUZZ_TIME seconds each
# (make fuzz FUZZ_TIME=600 for a longer hunt); skipped without clang
fuzz: test-deps
	@B=$(B) MAKE='$(MAKE)' sh scripts/fuzz.sh $(FUZZ_TIME)

FUZZ_BIN = $(patsubst tests/fuzz/%.c,$(B)/fuzz/%,$(wildcard tests/fuzz/fuzz_*.c))
fuzz-bins: $(FUZZ_BIN)
$(B)/fuzz/%: tests/fuzz/%.c tests/fuzz/fuzz.h $(B)/libvsxcore.a
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(PC_CFLAGS) -fsanitize=fuzzer -o $@ $< $(B)/libvsxcore.a $(LDLIBS)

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

# the power kernel's sample loops are worth vectorising (GCC's flags;
# the fuzz build with clang sets VECT_FLAGS empty)
VECT_FLAGS = -ftree-vectorize -fvect-cost-model=dynamic
$(B)/src/core/power.o: ALL_CFLAGS += $(VECT_FLAGS)
