# mk/fmu.mk — FMI 2.0 Co-Simulation units (fmu/, issue 17; README "FMUs").
#
#   make fmu        build/fmu/plant.fmu (the ODE rover), build/fmu/ade.fmu
#                   (one ADE), build/fmu/rover.fmu (two ADEs, the OBC's
#                   locomotion, the plant: the SIL run), each with its
#                   modelDescription.xml (written by fmu-xml from the model's
#                   own variable table), binaries/linux64/<model>.so and
#                   resources/ (the shipped rover files)
#   make test-fmu   (in make test) the CMocka test of the FMI layer, fmpy
#                   validate of each FMU and the Python masters of tests/fmu/
#                   (fmpy and libcosimpy importers)
#
# An FMU is a shared object, so everything in it is compiled with -fPIC in a
# build of its own: this Makefile re-entered with B=$(FMU_OBJ_B) (as unit-san
# does with its B). ODE is linked as the packaged libode.so (the local
# .deps/ode build is a non-PIC static library), hence ODE_PREFIX pointed
# nowhere in that build. fmu/fmi2.map exports only the fmi2* functions.
# The FMI 2.0 headers are the ones the pinned fmpy package ships
# (requirements.txt), found in the venv at build time, never committed.

FMU_OBJ_B   := build/fmu-obj
FMU_OUT     := build/fmu
FMPY_CCODE  := $(firstword $(wildcard $(VENV)/lib/python3*/site-packages/fmpy/c-code))
FMU_INC     := -Ifmu -isystem $(FMPY_CCODE)
FMU_CORE    := fmu/fmi2_cs.c fmu/fmi2_values.c fmu/fmu_var.c
FMU_MODELS  := plant ade rover

$(B)/obj/fmu/%.o: CFLAGS_X = $(HOST_CFLAGS) $(FMU_INC)

FMU_CORE_OBJ  = $(call obj,$(FMU_CORE))
FMU_plant_OBJ = $(call obj,fmu/plant_fmu.c)
FMU_ade_OBJ   = $(call obj,fmu/ade_fmu.c fmu/ade_fmu_io.c fmu/ade_fmu_tx.c)
FMU_rover_OBJ = $(call obj,fmu/rover_fmu.c)
# The plant takes a scenario file's terrain: the scenario layer and what it stands on.
FMU_plant_LIBS = $(LIB_SCENARIO) $(LIB_OBC) $(LIB_PORT) $(LIB_PLANT) $(HOSTLIB_LIBS) $(FW_LIBS)
FMU_rover_LIBS = $(LIB_HARNESS) $(LIB_SCENARIO) $(LIB_OBC) $(LIB_PORT) $(LIB_PLANT) $(HOSTLIB_LIBS) $(FW_LIBS)
FMU_rover_LDLIBS = -lode $(YAML_LDLIBS) -lm -lstdc++
FMU_ade_LIBS   = $(LIB_PORT) $(LIB_HOSTCAN) $(FW_LIBS)
FMU_plant_LDLIBS = -lode $(YAML_LDLIBS) -lm -lstdc++
FMU_ade_LDLIBS   = -lm

.SECONDEXPANSION:
$(B)/fmu/%.so: $(FMU_CORE_OBJ) $$(FMU_$$*_OBJ) $$(FMU_$$*_LIBS) fmu/fmi2.map
	@mkdir -p $(@D)
	$(CC) -shared -o $@ $(FMU_CORE_OBJ) $(FMU_$*_OBJ) $(FMU_$*_LIBS) -Wl,--version-script=fmu/fmi2.map \
	  -Wl,--no-undefined -Wl,-z,defs $(FMU_$*_LDLIBS)

$(B)/fmu/fmu-xml-%: $(call obj,fmu/fmu_xml_main.c fmu/fmu_xml.c) $(FMU_CORE_OBJ) $$(FMU_$$*_OBJ) $$(FMU_$$*_LIBS)
	@mkdir -p $(@D)
	$(CC) -o $@ $(call obj,fmu/fmu_xml_main.c fmu/fmu_xml.c) $(FMU_CORE_OBJ) $(FMU_$*_OBJ) $(FMU_$*_LIBS) \
	  $(FMU_$*_LDLIBS)

# The CMocka test of the FMI layer: its own small model, linked with the
# fmi2 objects of this build (tests/fmu/test_fmi2_cs.c).
FMU_TEST_BIN := $(B)/tests/fmu/test_fmi2_cs
$(B)/obj/tests/fmu/%.o: CFLAGS_X = $(TEST_CFLAGS) $(FMU_INC)
$(FMU_TEST_BIN): $(B)/obj/tests/fmu/test_fmi2_cs.o $(FMU_CORE_OBJ) $(call obj,fmu/fmu_xml.c)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $^ $(LDFLAGS) -lcmocka -lm

.PHONY: fmu fmu-objs fmu-check-fmpy test-fmu
fmu-objs: $(foreach m,$(FMU_MODELS),$(B)/fmu/$(m).so $(B)/fmu/fmu-xml-$(m))

fmu-check-fmpy:
	@test -n "$(FMPY_CCODE)" || { echo "fmu: fmpy (requirements.txt) is not installed in $(VENV)" >&2; exit 2; }

fmu: fmu-check-fmpy
	@$(MAKE) --no-print-directory B=$(FMU_OBJ_B) EXTRA_CFLAGS=-fPIC ODE_PREFIX=$(CURDIR)/$(FMU_OBJ_B)/no-local-ode \
	  fmu-objs
	@for m in $(FMU_MODELS); do \
	  scripts/fmu_pack.sh $$m $(FMU_OBJ_B)/fmu $(FMU_OUT) sil/rovers/ivbb.yaml sil/rovers/exomars.yaml || exit 1; \
	done

# The CMocka test of the FMI layer, then five checks, one line each in the
# results: fmpy validate and the refusals; the fmpy master against the
# in-process M4 (1 ms and 10 ms); two ADE instances in one process; libcosim
# against fmpy; rover.fmu (fmpy simulate) against the in-process M1, M2, M4.
FMU_TEST_WORK := $(B)/fmu-tests
test-fmu: fmu $(ADE_SIL_BIN) $(FMU_TEST_BIN)
	@mkdir -p $(FMU_TEST_WORK); rc=0; \
	  scripts/run_tests.sh fmu $(FMU_TEST_BIN) || rc=1; \
	  scripts/run_check.sh fmu-validate $(PY) tests/fmu/validate_fmus.py $(FMU_OUT) || rc=1; \
	  ADE_SIL_ROOT=$(CURDIR) scripts/run_check.sh fmu-cosim-m4 $(PY) tests/fmu/cosim_m4.py --fmu $(FMU_OUT) \
	    --sil $(ADE_SIL_BIN) --work $(FMU_TEST_WORK) || rc=1; \
	  TWIN_WORK=$(FMU_TEST_WORK) scripts/run_check.sh fmu-twins $(PY) tests/fmu/twin_check.py \
	    $(FMU_OUT)/ade.fmu || rc=1; \
	  scripts/run_check.sh fmu-libcosim $(PY) tests/fmu/cosim_libcosim.py $(FMU_OUT) || rc=1; \
	  ADE_SIL_ROOT=$(CURDIR) scripts/run_check.sh fmu-rover $(PY) tests/fmu/rover_validation.py $(FMU_OUT) \
	    $(ADE_SIL_BIN) $(FMU_TEST_WORK) || rc=1; \
	  exit $$rc

TEST_TARGETS += test-fmu

# make install (mk/install.mk) builds the FMUs when one is missing.
$(FMU_OUT)/plant.fmu $(FMU_OUT)/ade.fmu $(FMU_OUT)/rover.fmu &:
	@$(MAKE) --no-print-directory fmu
