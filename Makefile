# vsx: a terminal explorer for variable-stiffness actuator dynamics
VERSION = 0.1.0

PREFIX ?= /usr/local
BINDIR ?= $(PREFIX)/bin
MANPREFIX ?= $(PREFIX)/share/man
DATADIR ?= $(PREFIX)/share/vsx
# where bash-completion and zsh look for completions
BASHCOMPDIR ?= $(PREFIX)/share/bash-completion/completions
ZSHCOMPDIR ?= $(PREFIX)/share/zsh/site-functions
DESTDIR ?=

CC ?= cc
PKG_CONFIG ?= pkg-config
WARN = -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
ifeq ($(WERROR),1)
WARN += -Werror
endif
# CPPFLAGS, CFLAGS and LDFLAGS are the user's (GNU conventions): each
# compile gets CPPFLAGS and CFLAGS after vsx's own, each link LDFLAGS
CFLAGS ?= -O2 -g
ALL_CPPFLAGS = -D_DEFAULT_SOURCE -Iinclude -DVSX_VERSION='"$(VERSION)"' \
	-DVSX_DATADIR='"$(DATADIR)"' $(CPPFLAGS)
# -ffp-contract=off: no fused multiply-add where the vector paths (AVX2,
# AVX-512) could use one, so that every path gives the same bits
ALL_CFLAGS = -std=c11 $(WARN) -pthread -ffp-contract=off $(CFLAGS)
# cc_flag FLAG: FLAG if $(CC) takes it, else nothing
cc_flag = $(shell $(CC) $(1) -Werror -c -x c /dev/null -o /dev/null >/dev/null 2>&1 && echo $(1))
CORE_PKGS = fftw3 inih nlopt
PC_CFLAGS = $(shell $(PKG_CONFIG) --cflags $(CORE_PKGS) 2>/dev/null)
PC_LIBS = $(shell $(PKG_CONFIG) --libs $(CORE_PKGS) 2>/dev/null)
# these libraries linked statically where their archives are installed
# (Debian's -dev packages ship them), the others (nlopt ships none, the
# C library) as shared objects: fewer of them for every start to load
# and relocate. STATIC_LIBS= links them all dynamically.
STATIC_LIBS ?= fftw3 inih ncursesw tinfo
LD_STATIC := -Wl,-Bstatic
LD_DYNAMIC := -Wl,-Bdynamic
lib_link = $(if $(and $(filter $(1),$(STATIC_LIBS)),$(wildcard $(shell $(CC) \
	-print-file-name=lib$(1).a 2>/dev/null))),$(LD_STATIC) -l$(1) $(LD_DYNAMIC),-l$(1))
# pkg-config's words, each -lNAME through lib_link
link_words = $(foreach w,$(1),$(if $(filter -l%,$(w)),$(call lib_link,$(w:-l%=%)),$(w)))
LDLIBS = $(call link_words,$(PC_LIBS)) -lm -pthread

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
TUI_LIBS = $(call link_words,$(if $(TUI_PKGS),$(shell $(PKG_CONFIG) --libs $(TUI_PKGS) 2>/dev/null)))

.PHONY: FORCE all deps test-deps run check unit bench install install-files uninstall clean \
	asan valgrind fuzz fuzz-bins

all: deps $(B)/vsx

# The Debian packages, installed once per make run and before anything
# is compiled, whatever -j says: every object waits for $(B)/.flags,
# which waits for deps; the kind the goals need (test packages for the
# test goals) is decided here, so that apt-get never runs twice at once.
DEPS_KIND = $(if $(filter bench,$(MAKECMDGOALS)),bench,$(if $(filter \
	check unit asan valgrind fuzz test-deps,$(MAKECMDGOALS)),test,build))
deps:
	@scripts/deps.sh $(DEPS_KIND)

test-deps: deps

# objects follow the compiler and the flags too (PREFIX is compiled in)
FLAGS_LINE = $(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) $(PC_CFLAGS) $(TUI_CFLAGS) $(LDFLAGS)
$(B)/.flags: FORCE | deps
	@mkdir -p $(B)
	@echo '$(FLAGS_LINE)' | cmp -s - $@ || echo '$(FLAGS_LINE)' > $@

FORCE:

$(B)/%.o: %.c $(wildcard include/vsx/*.h) $(wildcard src/*/*.h) $(B)/.flags
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CPPFLAGS) $(PC_CFLAGS) $(TUI_CFLAGS) $(ALL_CFLAGS) -c -o $@ $<

# FFTW's wisdom for the transforms vsx plans, made here by
# src/gen/fftw_wisdom.c with this FFTW on this processor and taken in
# before the first plan (src/core/fft.c): the plans skip the planner's
# search. FFTW refuses it unless its version and SIMD are the build's.
WISDOM_OBJ = $(B)/gen/fftw_wisdom_data.o
$(B)/gen/fftw_wisdom: src/gen/fftw_wisdom.c $(B)/.flags
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CPPFLAGS) $(PC_CFLAGS) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $< $(LDLIBS)

$(B)/gen/fftw_wisdom_data.c: $(B)/gen/fftw_wisdom
	$(B)/gen/fftw_wisdom >$@.new && mv -f $@.new $@

$(B)/gen/fftw_wisdom_data.o: $(B)/gen/fftw_wisdom_data.c
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -c -o $@ $<

$(B)/libvsxcore.a: $(CORE_OBJ) $(WISDOM_OBJ)
	@mkdir -p $(B)
	rm -f $@
	ar rcs $@ $^

$(B)/vsx: $(CLI_OBJ) $(TUI_OBJ) $(B)/libvsxcore.a $(SAN_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) $(TUI_OBJ) $(SAN_OBJ) $(B)/libvsxcore.a $(TUI_LIBS) $(LDLIBS)

$(B)/tests/%: tests/unit/%.c tests/unit/check.h $(B)/libvsxcore.a $(SAN_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CPPFLAGS) $(PC_CFLAGS) $(shell $(PKG_CONFIG) --cflags cmocka) $(ALL_CFLAGS) \
		$(LDFLAGS) -o $@ $< $(SAN_OBJ) $(B)/libvsxcore.a $(shell $(PKG_CONFIG) --libs cmocka) $(LDLIBS)

run: all
	$(B)/vsx

# the whole suite: unit tests (cmocka), command-line and explorer tests,
# man page lint, FUZZ_TIME seconds of fuzzing per harness (0: none)
FUZZ_TIME = 5
check: test-deps all $(UNIT_BIN)
	@B=$(B) FUZZ_TIME=$(FUZZ_TIME) SANITIZER_LOG_DIR=$(SAN_LOG) scripts/run-tests.sh $(UNIT_BIN)

# the unit tests alone, no binary (CI builds and runs them with clang too:
# make B=build-clang CC=clang WERROR=1 unit)
unit: test-deps $(UNIT_BIN)
	@B=$(B) VSX_TESTS=unit scripts/run-tests.sh $(UNIT_BIN)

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
$(B)/sanitizer-options.o: $(B)/sanitizer-options.c $(B)/.flags
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -c -o $@ $<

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
	$(CC) $(ALL_CPPFLAGS) $(PC_CFLAGS) $(ALL_CFLAGS) $(LDFLAGS) -fsanitize=fuzzer -o $@ $< \
		$(B)/libvsxcore.a $(LDLIBS)

bench: all $(B)/bench/map_bench
	bench/map_vs_numpy.sh $(B)/vsx $(B)/bench/map_bench

# the in-process timings bench/map_vs_numpy.sh prints
$(B)/bench/map_bench: bench/map_bench.c $(B)/libvsxcore.a
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CPPFLAGS) $(PC_CFLAGS) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $< $(B)/libvsxcore.a $(LDLIBS)

# install-files copies what install built, and builds nothing itself
install: all
	@$(MAKE) --no-print-directory install-files

install-files:
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANPREFIX)/man1 $(DESTDIR)$(DATADIR)/presets \
		$(DESTDIR)$(BASHCOMPDIR) $(DESTDIR)$(ZSHCOMPDIR)
	install -m 755 $(B)/vsx $(DESTDIR)$(BINDIR)/vsx
	install -m 644 man/vsx.1 $(DESTDIR)$(MANPREFIX)/man1/vsx.1
	install -m 644 presets/*.preset $(DESTDIR)$(DATADIR)/presets/
	install -m 644 completions/vsx.bash $(DESTDIR)$(BASHCOMPDIR)/vsx
	install -m 644 completions/_vsx $(DESTDIR)$(ZSHCOMPDIR)/_vsx

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/vsx $(DESTDIR)$(MANPREFIX)/man1/vsx.1
	rm -f $(DESTDIR)$(DATADIR)/presets/*.preset
	rm -f $(DESTDIR)$(BASHCOMPDIR)/vsx $(DESTDIR)$(ZSHCOMPDIR)/_vsx
	-rmdir $(DESTDIR)$(DATADIR)/presets $(DESTDIR)$(DATADIR)

clean:
	rm -rf $(B)

# the power kernel's sample loops are worth vectorising: GCC's flags,
# each only where $(CC) takes it (clang lacks the cost model's)
VECT_FLAGS = $(call cc_flag,-ftree-vectorize) $(call cc_flag,-fvect-cost-model=dynamic)
$(B)/src/core/power.o $(B)/src/core/drive_sig.o: ALL_CFLAGS += $(VECT_FLAGS)
