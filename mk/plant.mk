# mk/plant.mk — the ODE rover plant (plant_ode/), the rover YAML loader
# (sil/src/yaml_doc.c, sil/src/rover_config.c), their tests and the benchmark.
#
#   make plant         build/lib/libplant.a and build/lib/librovercfg.a
#   make test-plant    tests/plant/test_*.c (CMocka), part of `make test`
#   make bench-plant   wall time per simulated second -> bench/plant.json
#
# Host code: gnu11 and double are fine here (not firmware), HOST_CFLAGS from
# the top-level Makefile; linked with ODE and libyaml.

PLANT_SRC     := $(sort $(wildcard plant_ode/src/*.c))
ROVERCFG_SRC  := sil/src/yaml_doc.c sil/src/rover_config.c
LIB_PLANT     := $(B)/lib/libplant.a
LIB_ROVERCFG  := $(B)/lib/librovercfg.a
PLANT_LDLIBS  := $(ODE_LDLIBS) $(shell pkg-config --libs yaml-0.1 2>/dev/null || echo -lyaml) -lm

$(LIB_PLANT): $(call obj,$(PLANT_SRC))
$(LIB_ROVERCFG): $(call obj,$(ROVERCFG_SRC))

# tests/plant/test_<x>.c is one suite; other tests/plant/*.c are shared fixtures.
PLANT_TEST_SRC     := $(sort $(wildcard tests/plant/test_*.c))
PLANT_TEST_HELPERS := $(filter-out $(PLANT_TEST_SRC),$(sort $(wildcard tests/plant/*.c)))
PLANT_TEST_BINS    := $(patsubst tests/plant/%.c,$(B)/tests/plant/%,$(PLANT_TEST_SRC))
PLANT_LIBS         := $(LIB_PLANT) $(LIB_ROVERCFG)

$(B)/tests/plant/%: $(B)/obj/tests/plant/%.o $(call obj,$(PLANT_TEST_HELPERS)) $(PLANT_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(call obj,$(PLANT_TEST_HELPERS)) $(PLANT_LIBS) $(LDFLAGS) \
	  -lcmocka $(PLANT_LDLIBS)

PLANT_BENCH := $(B)/bench/bench_plant
$(B)/obj/plant_ode/bench/%.o: CFLAGS_X = $(HOST_CFLAGS)
$(PLANT_BENCH): $(B)/obj/plant_ode/bench/bench_plant.o $(PLANT_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(PLANT_LIBS) $(LDFLAGS) $(PLANT_LDLIBS)

.PHONY: plant test-plant bench-plant
plant: $(PLANT_LIBS)

test-plant: $(PLANT_TEST_BINS)
	@ADE_SIL_ROOT=$(CURDIR) scripts/run_tests.sh plant $(PLANT_TEST_BINS)

bench-plant: $(PLANT_BENCH)
	@mkdir -p bench
	@ADE_SIL_ROOT=$(CURDIR) $(PLANT_BENCH) bench/plant.json

TEST_TARGETS += test-plant
