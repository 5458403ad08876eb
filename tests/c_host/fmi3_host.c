/*
 * A small FMI 3.0 host in C, the FMI 3 sibling of fmu_host.c, built for every platform of
 * PelvicAssist-fmi3.fmu (x86_64-linux natively, x86_64-windows with MinGW and run under Wine,
 * aarch64-linux run under qemu) by python_tests/test_fmi3_platforms.py, against the official
 * headers in third_party/fmi3/headers. It loads the FMU's shared library and checks, through
 * the C ABI only:
 *   Co-Simulation (eventModeUsed and earlyReturnAllowed false)
 *   1. an illegal call (fmi3DoStep before initialization) returns fmi3Error and is logged;
 *      this instance gets the resource path without its trailing separator (the FMU must
 *      accept both), every other one with it, as FMI 3.0 requires;
 *   2. a wrong instantiation token makes fmi3InstantiateCoSimulation return NULL, logged;
 *   3. 2 s of 1 ms fmi3DoStep with a hip-torque input: every step returns fmi3OK, asks for no
 *      event handling, no termination, does not return early and reports
 *      lastSuccessfulTime == t + h exactly (see LAST_TIME_TOLERANCE); the three pelvis angles
 *      (rad) of every step are written, %.17g, to OUT_CS;
 *   4. an FMU-state round trip: the state at 1 s is taken, serialized and deserialized; after
 *      the run it is set again and 1 s to 2 s is rerun; the angles must be bit-identical.
 *   Model Exchange
 *   5. the event loop of the FMI 3.0 standard over 2 s: the initial event iteration
 *      (fmi3UpdateDiscreteStates until discreteStatesNeedUpdate is false), then continuous-time
 *      mode integrated by a fixed-step classical Runge-Kutta method of 1 ms (fmi3SetTime,
 *      fmi3SetContinuousStates, fmi3GetContinuousStateDerivatives, the input set at each stage
 *      time), landing exactly on the nextEventTime the FMU reports, fmi3CompletedIntegratorStep
 *      after every step, fmi3GetEventIndicators after every step and event mode on a sign
 *      change (no root finding: the event is handled at the end of the step) or when the FMU
 *      asks for it. Every call must return fmi3OK, the FMU must not end the run, the angles
 *      must be finite; they are written, at the same 1 ms grid, to OUT_ME. The time events:
 *      consecutive nextEventTimes must differ by a constant, and the number of time events
 *      handled must equal the number of those times in (0, 2] s.
 * Usage: fmi3_host LIBRARY RESOURCE_PATH TOKEN OUT_CS OUT_ME VR_PSI VR_THETA VR_PHI
 *        VR_HIP_TORQUE_Y
 * RESOURCE_PATH is a native path (not a URI) of the unpacked resources folder; a trailing
 * separator is added if missing. VR_HIP_TORQUE_Y = -1 sets no input (for FMUs without one).
 * Exit status 0 when every check holds ("all checks passed"); 1 with a message per failed
 * check otherwise.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Lib;
static Lib lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(Lib l, const char *name) { return (void *)GetProcAddress(l, name); }
#define SEPARATOR '\\'
#else
#include <dlfcn.h>
typedef void *Lib;
static Lib lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(Lib l, const char *name) { return dlsym(l, name); }
#define SEPARATOR '/'
#endif

#define STEPS 2000
#define H 1e-3
#define STOP (STEPS * H)
/* How far lastSuccessfulTime may be from t + h (s). The FMI 3.0 standard allows it to deviate
 * (an FMU with a fixed internal step, such as the Reference FMUs, may report
 * nSteps * fixedInternalStepSize, a few ulp away); PelvicAssist's contract is exactly t + h,
 * so 0 unless built with -DLAST_TIME_TOLERANCE=... (for trying the host on another FMU). */
#ifndef LAST_TIME_TOLERANCE
#define LAST_TIME_TOLERANCE 0.0
#endif
/* At most this many event iterations (fmi3UpdateDiscreteStates calls) per event. */
#define MAX_ITERATIONS 100
/* At most this many time events are recorded (over 2 s). */
#define MAX_TIME_EVENTS 1000

/* The hip-torque input (N·m about the N frame's y axis) at t (s): 10 t (2 − t), from + and ×
 * only, so that it is the same double on every platform (no libm; built with
 * -ffp-contract=off, so no fused multiply-add either). The same as fmu_host.c's. */
static double torque_at(double t) { return 10.0 * t * (2.0 - t); }

/* Failed checks are all counted; the first MAX_SHOWN are printed. */
#ifndef MAX_SHOWN
#define MAX_SHOWN 30
#endif
static int failures = 0;
#define CHECK(cond, ...)                                                                    \
    do {                                                                                    \
        if (!(cond)) {                                                                      \
            if (failures < MAX_SHOWN) {                                                     \
                fprintf(stderr, "FAIL line %d: ", __LINE__);                                \
                fprintf(stderr, __VA_ARGS__);                                               \
                fprintf(stderr, "\n");                                                      \
            } else if (failures == MAX_SHOWN) {                                             \
                fprintf(stderr, "(further failures not shown)\n");                          \
            }                                                                               \
            failures++;                                                                     \
        }                                                                                   \
    } while (0)

/* Messages the FMU logged with status fmi3Error or worse (each refusal must add one). */
static int logged_errors = 0;

/* The instance environment is the instance's name, so that each message says whose it is. */
static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    printf("[%s %d %s] %s\n", env ? (const char *)env : "?", (int)status,
           category ? category : "?", message ? message : "");
    if (status >= fmi3Error) {
        logged_errors++;
    }
}

/* The FMU's functions, looked up by name (the header's fmi3XxxTYPE function types). */
static struct {
    fmi3GetVersionTYPE *GetVersion;
    fmi3InstantiateCoSimulationTYPE *InstantiateCoSimulation;
    fmi3InstantiateModelExchangeTYPE *InstantiateModelExchange;
    fmi3FreeInstanceTYPE *FreeInstance;
    fmi3EnterInitializationModeTYPE *EnterInitializationMode;
    fmi3ExitInitializationModeTYPE *ExitInitializationMode;
    fmi3EnterEventModeTYPE *EnterEventMode;
    fmi3TerminateTYPE *Terminate;
    fmi3GetFloat64TYPE *GetFloat64;
    fmi3SetFloat64TYPE *SetFloat64;
    fmi3GetFMUStateTYPE *GetFMUState;
    fmi3SetFMUStateTYPE *SetFMUState;
    fmi3FreeFMUStateTYPE *FreeFMUState;
    fmi3SerializedFMUStateSizeTYPE *SerializedFMUStateSize;
    fmi3SerializeFMUStateTYPE *SerializeFMUState;
    fmi3DeserializeFMUStateTYPE *DeserializeFMUState;
    fmi3GetNumberOfContinuousStatesTYPE *GetNumberOfContinuousStates;
    fmi3GetNumberOfEventIndicatorsTYPE *GetNumberOfEventIndicators;
    fmi3UpdateDiscreteStatesTYPE *UpdateDiscreteStates;
    fmi3EnterContinuousTimeModeTYPE *EnterContinuousTimeMode;
    fmi3CompletedIntegratorStepTYPE *CompletedIntegratorStep;
    fmi3SetTimeTYPE *SetTime;
    fmi3SetContinuousStatesTYPE *SetContinuousStates;
    fmi3GetContinuousStateDerivativesTYPE *GetContinuousStateDerivatives;
    fmi3GetEventIndicatorsTYPE *GetEventIndicators;
    fmi3GetContinuousStatesTYPE *GetContinuousStates;
    fmi3DoStepTYPE *DoStep;
} F;

#define LOAD(name)                                                                          \
    F.name = (fmi3##name##TYPE *)lib_sym(lib, "fmi3" #name);                                \
    if (!F.name) {                                                                          \
        fprintf(stderr, "missing symbol fmi3%s\n", #name);                                  \
        return 1;                                                                           \
    }

/* The run's settings, from the command line. */
static fmi3ValueReference angle_vrs[3];
static fmi3ValueReference torque_vr;
static int has_torque;

/* A value reference: a decimal in [0, 2^32), or -1 (none) where allowed. */
static int parse_vr(const char *s, int allow_none, fmi3ValueReference *vr, int *present) {
    char *end = NULL;
    long long v = strtoll(s, &end, 10);
    if (end == s || *end != '\0') {
        return 0;
    }
    if (v == -1 && allow_none) {
        *present = 0;
        return 1;
    }
    if (v < 0 || v > 0xFFFFFFFFLL) {
        return 0;
    }
    *vr = (fmi3ValueReference)v;
    *present = 1;
    return 1;
}

/* |x|, without libm. */
static double absd(double x) { return x < 0.0 ? -x : x; }

static int finite3(const double q[3]) { return isfinite(q[0]) && isfinite(q[1]) && isfinite(q[2]); }

static fmi3Status set_torque(fmi3Instance m, double t) {
    double tau = torque_at(t);
    return has_torque ? F.SetFloat64(m, &torque_vr, 1, &tau, 1) : fmi3OK;
}

/* ------------------------------------------------------------------------------------------
 * Co-Simulation
 * ---------------------------------------------------------------------------------------- */

static double cs_run[STEPS][3];

/* One 1 ms fmi3DoStep from t with the torque at t, and its out-arguments checked; 0 when the
 * run cannot go on (not fmi3OK, or the FMU asks to terminate). */
static int cs_step(fmi3Instance c, int k, fmi3Boolean no_set_prior) {
    double t = k * H;
    fmi3Boolean event_handling = fmi3True, terminate = fmi3True, early = fmi3True;
    fmi3Float64 last = -1.0;
    CHECK(set_torque(c, t) == fmi3OK, "set torque before step %d", k);
    fmi3Status s = F.DoStep(c, t, H, no_set_prior, &event_handling, &terminate, &early, &last);
    CHECK(s == fmi3OK, "fmi3DoStep %d (t = %.17g s) returned %d", k, t, (int)s);
    CHECK(!event_handling, "fmi3DoStep %d asks for event handling (event mode not used)", k);
    CHECK(!terminate, "fmi3DoStep %d asks to terminate the simulation", k);
    CHECK(!early, "fmi3DoStep %d returned early (early return not allowed)", k);
    CHECK(absd(last - (t + H)) <= LAST_TIME_TOLERANCE,
          "fmi3DoStep %d: lastSuccessfulTime %.17g s, not t + h = %.17g s", k, last, t + H);
    return s == fmi3OK && !terminate;
}

static int co_simulation(const char *token, const char *resources, const char *bare) {
    /* 1. An illegal call sequence is an error, not a crash. */
    int before = logged_errors;
    fmi3Instance c = F.InstantiateCoSimulation("illegal", token, bare, fmi3False, fmi3False,
                                               fmi3False, fmi3False, NULL, 0, (void *)"illegal",
                                               logger, NULL);
    CHECK(c != NULL, "fmi3InstantiateCoSimulation (resource path without a trailing separator)");
    if (c) {
        fmi3Boolean e, t, r;
        fmi3Float64 last;
        CHECK(F.DoStep(c, 0.0, H, fmi3True, &e, &t, &r, &last) == fmi3Error,
              "fmi3DoStep before initialization is not fmi3Error");
        CHECK(logged_errors > before, "the illegal call was not logged as an error");
        F.FreeInstance(c);
    }

    /* 2. A wrong instantiation token is refused. */
    before = logged_errors;
    c = F.InstantiateCoSimulation("token", "{00000000-0000-0000-0000-000000000000}", resources,
                                  fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                                  (void *)"token", logger, NULL);
    CHECK(c == NULL, "a wrong instantiation token was accepted");
    CHECK(logged_errors > before, "the wrong instantiation token was not logged as an error");
    if (c) {
        F.FreeInstance(c);
    }

    /* 3. 2 s of 1 ms steps with a hip-torque input. */
    c = F.InstantiateCoSimulation("cs", token, resources, fmi3False, fmi3False, fmi3False,
                                  fmi3False, NULL, 0, (void *)"cs", logger, NULL);
    if (!c) {
        fprintf(stderr, "fmi3InstantiateCoSimulation failed\n");
        return 0;
    }
    CHECK(F.EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, STOP) == fmi3OK,
          "CS fmi3EnterInitializationMode");
    CHECK(set_torque(c, 0.0) == fmi3OK, "set torque in initialization mode");
    CHECK(F.ExitInitializationMode(c) == fmi3OK, "CS fmi3ExitInitializationMode");
    fmi3FMUState at_1s = NULL;
    int k = 0;
    for (; k < STEPS; k++) {
        if (k == STEPS / 2) {
            CHECK(F.GetFMUState(c, &at_1s) == fmi3OK && at_1s, "fmi3GetFMUState at 1 s");
        }
        /* The state at 1 s is set again after the run: from then on, a state prior to the
         * current point may be set. */
        if (!cs_step(c, k, k < STEPS / 2 ? fmi3True : fmi3False)) break;
        CHECK(F.GetFloat64(c, angle_vrs, 3, cs_run[k], 3) == fmi3OK, "CS get angles %d", k);
        CHECK(finite3(cs_run[k]), "CS angles not finite after step %d", k);
    }
    if (k < STEPS) {
        CHECK(0, "the CS run stopped at step %d (t = %g s)", k, k * H);
        F.FreeInstance(c);
        return 1;
    }

    /* 4. FMU state: serialize, deserialize, set, rerun the second second. */
    size_t size = 0;
    CHECK(F.SerializedFMUStateSize(c, at_1s, &size) == fmi3OK && size > 0, "state size");
    fmi3Byte *bytes = (fmi3Byte *)calloc(size ? size : 1, 1);
    CHECK(F.SerializeFMUState(c, at_1s, bytes, size) == fmi3OK, "fmi3SerializeFMUState");
    fmi3FMUState restored = NULL;
    CHECK(F.DeserializeFMUState(c, bytes, size, &restored) == fmi3OK && restored,
          "fmi3DeserializeFMUState");
    CHECK(F.SetFMUState(c, restored) == fmi3OK, "fmi3SetFMUState");
    for (k = STEPS / 2; k < STEPS; k++) {
        double got[3];
        if (!cs_step(c, k, fmi3True)) break;
        CHECK(F.GetFloat64(c, angle_vrs, 3, got, 3) == fmi3OK, "CS get angles (rerun) %d", k);
        CHECK(memcmp(got, cs_run[k], sizeof got) == 0, "rerun differs at step %d", k);
    }
    CHECK(F.FreeFMUState(c, &at_1s) == fmi3OK && !at_1s, "fmi3FreeFMUState");
    CHECK(F.FreeFMUState(c, &restored) == fmi3OK && !restored, "fmi3FreeFMUState (restored)");
    free(bytes);
    if (k == STEPS) {
        CHECK(F.Terminate(c) == fmi3OK, "CS fmi3Terminate");
    }
    F.FreeInstance(c);
    printf("CS: %d steps of %g s, FMU state of %lu bytes\n", STEPS, H, (unsigned long)size);
    return 1;
}

/* ------------------------------------------------------------------------------------------
 * Model Exchange
 * ---------------------------------------------------------------------------------------- */

static double me_run[STEPS][3];

typedef struct {
    fmi3Instance m;
    size_t nx, nz;
    double *x, *x0, *xs, *k[4], *z, *z_prev;
    fmi3Boolean next_defined, terminated;
    double next_time;
    /* The nextEventTimes reported, in order (each one once). */
    double reported[MAX_TIME_EVENTS];
    int n_reported;
    int time_events, state_events, step_events;
} Me;

/* The state derivatives at (t, x): the input at t too. */
static void derivatives(Me *me, double t, const double *x, double *dx) {
    CHECK(F.SetTime(me->m, t) == fmi3OK, "fmi3SetTime(%.17g)", t);
    CHECK(set_torque(me->m, t) == fmi3OK, "set torque at %.17g s", t);
    CHECK(F.SetContinuousStates(me->m, x, me->nx) == fmi3OK, "fmi3SetContinuousStates");
    CHECK(F.GetContinuousStateDerivatives(me->m, dx, me->nx) == fmi3OK,
          "fmi3GetContinuousStateDerivatives at %.17g s", t);
}

/* One classical Runge-Kutta step of h from t; the FMU is left at (t + h, x(t + h)). */
static void rk4(Me *me, double t, double h) {
    size_t n = me->nx, i;
    memcpy(me->x0, me->x, n * sizeof(double));
    derivatives(me, t, me->x0, me->k[0]);
    for (i = 0; i < n; i++) me->xs[i] = me->x0[i] + 0.5 * h * me->k[0][i];
    derivatives(me, t + 0.5 * h, me->xs, me->k[1]);
    for (i = 0; i < n; i++) me->xs[i] = me->x0[i] + 0.5 * h * me->k[1][i];
    derivatives(me, t + 0.5 * h, me->xs, me->k[2]);
    for (i = 0; i < n; i++) me->xs[i] = me->x0[i] + h * me->k[2][i];
    derivatives(me, t + h, me->xs, me->k[3]);
    for (i = 0; i < n; i++) {
        me->x[i] = me->x0[i] + h / 6.0 * (me->k[0][i] + 2.0 * me->k[1][i] + 2.0 * me->k[2][i] +
                                          me->k[3][i]);
    }
    CHECK(F.SetTime(me->m, t + h) == fmi3OK, "fmi3SetTime(%.17g)", t + h);
    CHECK(set_torque(me->m, t + h) == fmi3OK, "set torque at %.17g s", t + h);
    CHECK(F.SetContinuousStates(me->m, me->x, n) == fmi3OK, "fmi3SetContinuousStates");
}

/* The event iteration in event mode at t; then continuous-time mode again (unless the FMU
 * ended the run) with the event indicators read afresh, and the states if they changed or
 * this is the initial event iteration. */
static void event_iteration(Me *me, double t, int initial) {
    fmi3Boolean need_update = fmi3True, values_changed = fmi3False;
    int iterations = 0;
    while (need_update && !me->terminated) {
        fmi3Boolean terminate = fmi3False, nominals = fmi3False, values = fmi3False;
        fmi3Boolean defined = fmi3False;
        fmi3Float64 next = 0.0;
        fmi3Status s = F.UpdateDiscreteStates(me->m, &need_update, &terminate, &nominals, &values,
                                              &defined, &next);
        CHECK(s == fmi3OK, "fmi3UpdateDiscreteStates at %.17g s returned %d", t, (int)s);
        if (s != fmi3OK) {
            me->terminated = fmi3True;
            return;
        }
        values_changed = values_changed || values;
        if (terminate) {
            me->terminated = fmi3True;
            CHECK(0, "the FMU ended the run (terminateSimulation) at %.17g s", t);
            return;
        }
        me->next_defined = defined;
        if (defined) {
            CHECK(next > t, "nextEventTime %.17g s is not after the event at %.17g s", next, t);
            if (!(next > t)) {
                me->next_defined = fmi3False; /* would never advance */
            } else if (me->n_reported == 0 || me->reported[me->n_reported - 1] != next) {
                if (me->n_reported < MAX_TIME_EVENTS) me->reported[me->n_reported++] = next;
            }
            me->next_time = next;
        }
        if (++iterations >= MAX_ITERATIONS && need_update) {
            CHECK(0, "no end of the event iteration at %.17g s after %d updates", t, iterations);
            me->terminated = fmi3True;
            return;
        }
    }
    CHECK(F.EnterContinuousTimeMode(me->m) == fmi3OK, "fmi3EnterContinuousTimeMode at %.17g s", t);
    if (values_changed || initial) {
        CHECK(F.GetContinuousStates(me->m, me->x, me->nx) == fmi3OK, "fmi3GetContinuousStates");
    }
    CHECK(F.GetEventIndicators(me->m, me->z_prev, me->nz) == fmi3OK, "fmi3GetEventIndicators");
}

static int crossed(double before, double after) {
    return (before <= 0.0 && after > 0.0) || (before > 0.0 && after <= 0.0);
}

static int model_exchange(const char *token, const char *resources) {
    Me me0, *me = &me0;
    memset(me, 0, sizeof *me);
    me->m = F.InstantiateModelExchange("me", token, resources, fmi3False, fmi3False, (void *)"me",
                                       logger);
    if (!me->m) {
        fprintf(stderr, "fmi3InstantiateModelExchange failed\n");
        return 0;
    }
    CHECK(F.GetNumberOfContinuousStates(me->m, &me->nx) == fmi3OK, "number of states");
    CHECK(F.GetNumberOfEventIndicators(me->m, &me->nz) == fmi3OK, "number of event indicators");
    /* One buffer for every vector (+1 so that none has size 0). */
    double *buf = (double *)calloc(7 * me->nx + 2 * me->nz + 1, sizeof(double));
    me->x = buf;
    me->x0 = me->x + me->nx;
    me->xs = me->x0 + me->nx;
    for (int i = 0; i < 4; i++) me->k[i] = me->xs + (i + 1) * me->nx;
    me->z = me->k[3] + me->nx;
    me->z_prev = me->z + me->nz;

    CHECK(F.EnterInitializationMode(me->m, fmi3False, 0.0, 0.0, fmi3True, STOP) == fmi3OK,
          "ME fmi3EnterInitializationMode");
    CHECK(set_torque(me->m, 0.0) == fmi3OK, "ME set torque in initialization mode");
    CHECK(F.ExitInitializationMode(me->m) == fmi3OK, "ME fmi3ExitInitializationMode");
    /* After initialization a Model Exchange FMU is in event mode. */
    event_iteration(me, 0.0, 1);

    double t = 0.0;
    for (int k = 0; k < STEPS && !me->terminated; k++) {
        double grid = (k + 1) * H;
        while (t < grid && !me->terminated) {
            /* Land exactly on a time event in this step (or within a hair past its end). */
            double end = grid;
            int time_event = 0;
            if (me->next_defined && me->next_time <= grid + 1e-9 * H) {
                end = me->next_time;
                time_event = 1;
            }
            if (end > t) {
                if (me->nx > 0) {
                    rk4(me, t, end - t);
                } else {
                    CHECK(F.SetTime(me->m, end) == fmi3OK, "fmi3SetTime(%.17g)", end);
                    CHECK(set_torque(me->m, end) == fmi3OK, "set torque at %.17g s", end);
                }
                t = end;
            }
            fmi3Boolean enter = fmi3False, terminate = fmi3False;
            CHECK(F.CompletedIntegratorStep(me->m, fmi3True, &enter, &terminate) == fmi3OK,
                  "fmi3CompletedIntegratorStep at %.17g s", t);
            if (terminate) {
                me->terminated = fmi3True;
                CHECK(0, "the FMU ended the run (fmi3CompletedIntegratorStep) at %.17g s", t);
                break;
            }
            CHECK(F.GetEventIndicators(me->m, me->z, me->nz) == fmi3OK,
                  "fmi3GetEventIndicators at %.17g s", t);
            int state_event = 0;
            for (size_t i = 0; i < me->nz; i++) {
                state_event = state_event || crossed(me->z_prev[i], me->z[i]);
            }
            if (time_event || state_event || enter) {
                me->time_events += time_event;
                me->state_events += state_event;
                me->step_events += enter ? 1 : 0;
                CHECK(F.EnterEventMode(me->m) == fmi3OK, "fmi3EnterEventMode at %.17g s", t);
                event_iteration(me, t, 0);
            } else {
                memcpy(me->z_prev, me->z, me->nz * sizeof(double));
            }
        }
        if (me->terminated) break;
        CHECK(F.GetFloat64(me->m, angle_vrs, 3, me_run[k], 3) == fmi3OK, "ME get angles %d", k);
        CHECK(finite3(me_run[k]), "ME angles not finite at step %d", k);
    }

    /* The time events: evenly spaced as reported, and every one in (0, 2] s handled. */
    int expected = 0;
    double period = 0.0;
    if (me->n_reported > 0) {
        if (me->n_reported > 1) period = me->reported[1] - me->reported[0];
        for (int i = 2; i < me->n_reported; i++) {
            double d = me->reported[i] - me->reported[i - 1];
            CHECK(absd(d - period) <= 1e-12, "time events %.17g s and %.17g s are %.17g s apart, "
                  "not %.17g s", me->reported[i - 1], me->reported[i], d, period);
        }
        for (int i = 0; i < me->n_reported; i++) {
            expected += me->reported[i] > 0.0 && me->reported[i] <= STOP + 1e-9 * H;
        }
    }
    CHECK(!me->terminated, "the ME run did not reach %g s", STOP);
    if (!me->terminated) {
        CHECK(me->time_events == expected, "%d time events handled, %d reported in (0, %g] s",
              me->time_events, expected, STOP);
        CHECK(F.Terminate(me->m) == fmi3OK, "ME fmi3Terminate");
    }
    F.FreeInstance(me->m);
    free(buf);
    printf("ME: %lu continuous states, %lu event indicators; %d time events", (unsigned long)me->nx,
           (unsigned long)me->nz, me->time_events);
    if (me->n_reported > 0) {
        printf(" (first at %.17g s, every %.17g s)", me->reported[0], period);
    }
    printf(", %d state events, %d step events over %g s\n", me->state_events, me->step_events,
           STOP);
    return 1;
}

static int write_angles(const char *path, double run[STEPS][3]) {
    FILE *out = fopen(path, "w");
    if (!out) {
        fprintf(stderr, "cannot write %s\n", path);
        return 0;
    }
    for (int k = 0; k < STEPS; k++) {
        fprintf(out, "%.17g %.17g %.17g %.17g\n", (k + 1) * H, run[k][0], run[k][1], run[k][2]);
    }
    return fclose(out) == 0;
}

int main(int argc, char **argv) {
    int present = 0;
    if (argc != 10 || !parse_vr(argv[6], 0, &angle_vrs[0], &present) ||
        !parse_vr(argv[7], 0, &angle_vrs[1], &present) ||
        !parse_vr(argv[8], 0, &angle_vrs[2], &present) ||
        !parse_vr(argv[9], 1, &torque_vr, &has_torque)) {
        fprintf(stderr, "usage: %s LIBRARY RESOURCE_PATH TOKEN OUT_CS OUT_ME VR_PSI VR_THETA "
                        "VR_PHI VR_HIP_TORQUE_Y\n(value references: 0 to 2^32 - 1; "
                        "VR_HIP_TORQUE_Y -1 for no input)\n", argv[0]);
        return 1;
    }
    const char *token = argv[3];
    /* The resource path with a trailing separator (FMI 3.0) and without one. */
    static char resources[4096], bare[4096];
    size_t n = strlen(argv[2]);
    if (n == 0 || n + 2 > sizeof resources) {
        fprintf(stderr, "bad resource path %s\n", argv[2]);
        return 1;
    }
    memcpy(bare, argv[2], n + 1);
    while (n > 1 && (bare[n - 1] == '/' || bare[n - 1] == SEPARATOR)) bare[--n] = '\0';
    memcpy(resources, bare, n);
    resources[n] = SEPARATOR;
    resources[n + 1] = '\0';

    Lib lib = lib_open(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 1;
    }
    LOAD(GetVersion)
    LOAD(InstantiateCoSimulation)
    LOAD(InstantiateModelExchange)
    LOAD(FreeInstance)
    LOAD(EnterInitializationMode)
    LOAD(ExitInitializationMode)
    LOAD(EnterEventMode)
    LOAD(Terminate)
    LOAD(GetFloat64)
    LOAD(SetFloat64)
    LOAD(GetFMUState)
    LOAD(SetFMUState)
    LOAD(FreeFMUState)
    LOAD(SerializedFMUStateSize)
    LOAD(SerializeFMUState)
    LOAD(DeserializeFMUState)
    LOAD(GetNumberOfContinuousStates)
    LOAD(GetNumberOfEventIndicators)
    LOAD(UpdateDiscreteStates)
    LOAD(EnterContinuousTimeMode)
    LOAD(CompletedIntegratorStep)
    LOAD(SetTime)
    LOAD(SetContinuousStates)
    LOAD(GetContinuousStateDerivatives)
    LOAD(GetEventIndicators)
    LOAD(GetContinuousStates)
    LOAD(DoStep)
    CHECK(strcmp(F.GetVersion(), fmi3Version) == 0, "version %s", F.GetVersion());

    if (!co_simulation(token, resources, bare) || !model_exchange(token, resources)) {
        return 1;
    }
    if (!write_angles(argv[4], cs_run) || !write_angles(argv[5], me_run)) {
        return 1;
    }
    double largest = 0.0;
    for (int k = 0; k < STEPS; k++) {
        for (int i = 0; i < 3; i++) {
            double d = absd(cs_run[k][i] - me_run[k][i]);
            largest = d > largest ? d : largest;
        }
    }
    printf("largest |CS - ME| difference of the angles over %g s: %.3e\n", STOP, largest);
    if (failures) {
        fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    printf("fmi3_host: all checks passed\n");
    return 0;
}
