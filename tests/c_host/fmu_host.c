/*
 * A small FMI 2.0 Co-Simulation host in C, built for every platform of PelvicAssist.fmu
 * (linux64 natively, win64 with MinGW and run under Wine, aarch64-linux run under qemu) by
 * python_tests/test_platforms.py. It loads the FMU's shared library and checks, through the
 * C ABI only:
 *   1. an illegal call (fmi2DoStep before initialization) returns fmi2Error;
 *   2. a wrong GUID makes fmi2Instantiate return NULL;
 *   3. 2 s of 1 ms steps with a hip-torque input; every step returns fmi2OK and the three
 *      pelvis angles (rad) of every step are written, %.17g, to OUT;
 *   4. an FMU-state round trip: the state at 1 s is taken, serialized and deserialized;
 *      after the run it is set again and 1 s to 2 s is rerun; the angles must be bit-identical.
 * Usage: fmu_host LIBRARY RESOURCE_URI GUID OUT VR_PSI VR_THETA VR_PHI VR_HIP_TORQUE_Y
 * Exit status 0 when every check holds; 1 with a message otherwise.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Lib;
static Lib lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(Lib l, const char *name) { return (void *)GetProcAddress(l, name); }
#else
#include <dlfcn.h>
typedef void *Lib;
static Lib lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(Lib l, const char *name) { return dlsym(l, name); }
#endif

#define STEPS 2000
#define H 1e-3

/* The hip-torque input (N·m about the N frame's y axis) at t (s): 10 t (2 − t), from + and ×
 * only, so that it is the same double on every platform (no libm; built with
 * -ffp-contract=off, so no fused multiply-add either). */
static double torque_at(double t) { return 10.0 * t * (2.0 - t); }

static int failures = 0;
#define CHECK(cond, ...)                                                                    \
    do {                                                                                    \
        if (!(cond)) {                                                                      \
            fprintf(stderr, "FAIL line %d: ", __LINE__);                                    \
            fprintf(stderr, __VA_ARGS__);                                                   \
            fprintf(stderr, "\n");                                                          \
            failures++;                                                                     \
        }                                                                                   \
    } while (0)

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    printf("[%s %d %s] ", name ? name : "?", (int)status, category ? category : "?");
    va_start(args, message);
    vprintf(message, args);
    va_end(args);
    printf("\n");
}

static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

#define LOAD(name)                                                                          \
    name##TYPE *name = (name##TYPE *)lib_sym(lib, #name);                                   \
    if (!name) {                                                                            \
        fprintf(stderr, "missing symbol %s\n", #name);                                      \
        return 1;                                                                           \
    }

int main(int argc, char **argv) {
    if (argc != 9) {
        fprintf(stderr, "usage: %s LIBRARY RESOURCE_URI GUID OUT VR_PSI VR_THETA VR_PHI "
                        "VR_HIP_TORQUE_Y\n", argv[0]);
        return 1;
    }
    const char *resources = argv[2], *guid = argv[3];
    fmi2ValueReference angles[3] = {(fmi2ValueReference)atoi(argv[5]),
                                    (fmi2ValueReference)atoi(argv[6]),
                                    (fmi2ValueReference)atoi(argv[7])};
    fmi2ValueReference torque = (fmi2ValueReference)atoi(argv[8]);
    Lib lib = lib_open(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 1;
    }
    LOAD(fmi2GetVersion)
    LOAD(fmi2Instantiate)
    LOAD(fmi2FreeInstance)
    LOAD(fmi2SetupExperiment)
    LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode)
    LOAD(fmi2Terminate)
    LOAD(fmi2DoStep)
    LOAD(fmi2GetReal)
    LOAD(fmi2SetReal)
    LOAD(fmi2GetFMUstate)
    LOAD(fmi2SetFMUstate)
    LOAD(fmi2FreeFMUstate)
    LOAD(fmi2SerializedFMUstateSize)
    LOAD(fmi2SerializeFMUstate)
    LOAD(fmi2DeSerializeFMUstate)
    CHECK(strcmp(fmi2GetVersion(), "2.0") == 0, "version %s", fmi2GetVersion());

    /* 1. An illegal call sequence is an error, not a crash. */
    fmi2Component c = fmi2Instantiate("illegal", fmi2CoSimulation, guid, resources, &callbacks,
                                      fmi2False, fmi2False);
    CHECK(c != NULL, "instantiate");
    if (c) {
        CHECK(fmi2DoStep(c, 0.0, H, fmi2True) == fmi2Error, "doStep before initialization");
        fmi2FreeInstance(c);
    }

    /* 2. A wrong GUID is refused. */
    c = fmi2Instantiate("guid", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}",
                        resources, &callbacks, fmi2False, fmi2False);
    CHECK(c == NULL, "a wrong GUID was accepted");

    /* 3. 2 s of 1 ms steps with a hip-torque input. */
    c = fmi2Instantiate("run", fmi2CoSimulation, guid, resources, &callbacks, fmi2False,
                        fmi2False);
    if (!c) {
        fprintf(stderr, "instantiate failed\n");
        return 1;
    }
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, STEPS * H) == fmi2OK, "setup");
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK, "enter initialization");
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK, "exit initialization");
    static double run[STEPS][3];
    fmi2FMUstate at_1s = NULL;
    for (int k = 0; k < STEPS; k++) {
        double t = k * H;
        double tau = torque_at(t);
        CHECK(fmi2SetReal(c, &torque, 1, &tau) == fmi2OK, "set torque");
        if (k == STEPS / 2) {
            CHECK(fmi2GetFMUstate(c, &at_1s) == fmi2OK, "get state");
        }
        fmi2Status s = fmi2DoStep(c, t, H, fmi2True);
        CHECK(s == fmi2OK, "step %d returned %d", k, (int)s);
        CHECK(fmi2GetReal(c, angles, 3, run[k]) == fmi2OK, "get angles");
    }

    /* 4. FMU state: serialize, deserialize, set, rerun the second second. */
    size_t size = 0;
    CHECK(fmi2SerializedFMUstateSize(c, at_1s, &size) == fmi2OK && size > 0, "state size");
    char *bytes = (char *)malloc(size);
    CHECK(fmi2SerializeFMUstate(c, at_1s, bytes, size) == fmi2OK, "serialize");
    fmi2FMUstate restored = NULL;
    CHECK(fmi2DeSerializeFMUstate(c, bytes, size, &restored) == fmi2OK, "deserialize");
    CHECK(fmi2SetFMUstate(c, restored) == fmi2OK, "set state");
    for (int k = STEPS / 2; k < STEPS; k++) {
        double t = k * H, got[3];
        double tau = torque_at(t);
        fmi2SetReal(c, &torque, 1, &tau);
        CHECK(fmi2DoStep(c, t, H, fmi2True) == fmi2OK, "rerun step %d", k);
        fmi2GetReal(c, angles, 3, got);
        CHECK(memcmp(got, run[k], sizeof got) == 0, "rerun differs at step %d", k);
    }
    CHECK(fmi2FreeFMUstate(c, &at_1s) == fmi2OK, "free state");
    CHECK(fmi2FreeFMUstate(c, &restored) == fmi2OK, "free restored state");
    free(bytes);
    CHECK(fmi2Terminate(c) == fmi2OK, "terminate");
    fmi2FreeInstance(c);

    FILE *out = fopen(argv[4], "w");
    if (!out) {
        fprintf(stderr, "cannot write %s\n", argv[4]);
        return 1;
    }
    for (int k = 0; k < STEPS; k++) {
        fprintf(out, "%.17g %.17g %.17g %.17g\n", (k + 1) * H, run[k][0], run[k][1], run[k][2]);
    }
    fclose(out);
    if (failures) {
        fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    printf("fmu_host: all checks passed\n");
    return 0;
}
