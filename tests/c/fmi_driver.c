/* An FMI 2.0 importer in C, built the way simulation tools are: it loads an
 * FMU's binary at run time (LoadLibrary/GetProcAddress on Windows,
 * dlopen/dlsym elsewhere), resolves every function by name, and runs the whole
 * sequence of a scenario, Co-Simulation or Model Exchange. One source for
 * every platform:
 * tests/fmu_platforms.rs compiles it with each target's C compiler, runs
 * each platform's binary (win64 under Wine) and compares the results.
 *
 * usage: fmi_driver <binary> <resource URI> <scenario file>
 *        fmi_driver --instantiate <binary> <resource URI> <GUID>
 *                   (instantiate and free only: checks a resource URI form)
 *
 * Scenario file, one statement a line, '#' starts a comment. Reals are the 16
 * hex digits of their IEEE-754 bits, so that every platform's C library reads
 * exactly the same numbers:
 *   guid <GUID>
 *   type cs                       (cs: Co-Simulation; me: Model Exchange)
 *   states <nx>  indicators <nz>  (me: the numbers of the modelDescription)
 *   substeps <k>                  (me: the driver's classical RK4 takes k
 *                                 fixed steps per communication step)
 *   tolerance|start|stop|step <bits>
 *   real <vr> <bits>              a parameter, set before initialization
 *   integer <vr> <int>
 *   boolean <vr> 0|1
 *   input <vr> <value bits> <rate bits>
 *                                 the ramp u(t) = value + rate (t - start),
 *                                 set at each communication point: in CS
 *                                 with its slope (fmi2SetRealInputDerivatives),
 *                                 in ME held until the next one
 *   output <vr> <name>
 *   checkpoint <k>                the step before which the FMU state is
 *                                 saved, then restored and replayed
 * Output on stdout: "time,<names>" and one row per communication point
 * (%.17g), then (ME) one "event <t> <indicators>" line per event the driver
 * found (an indicator changed sign, or fmi2CompletedIntegratorStep asked),
 * then one "replay ..." line per state round trip.
 *
 * Model Exchange is driven as a simple fixed-step importer does (FMI 2.0
 * section 3.2.4's pseudo code): after initialization the event iteration,
 * then per step fmi2SetTime, fmi2SetContinuousStates and fmi2GetDerivatives
 * at each RK4 stage, at its end the event indicators and
 * fmi2CompletedIntegratorStep; at a sign change or a request, Event Mode,
 * fmi2NewDiscreteStates until nothing changes, and back. Events are found
 * at the step's end, not located within it.
 * Exit status: 0 success, 1 an FMI call failed or a replay differed,
 * 2 usage or scenario error. */
#define __USE_MINGW_ANSI_STDIO 1 /* C99 printf for %.17g under mingw */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t library_open(const char *path) {
    /* As importers do: the DLL's own folder is searched for its dependencies. */
    return LoadLibraryExA(path, NULL, LOAD_WITH_ALTERED_SEARCH_PATH);
}
static void *library_symbol(library_t lib, const char *name) {
    return (void *)GetProcAddress(lib, name);
}
static void library_close(library_t lib) { FreeLibrary(lib); }
static void library_error(char *buf, size_t n) {
    snprintf(buf, n, "Windows error %lu", (unsigned long)GetLastError());
}
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t library_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *library_symbol(library_t lib, const char *name) { return dlsym(lib, name); }
static void library_close(library_t lib) { dlclose(lib); }
static void library_error(char *buf, size_t n) {
    const char *e = dlerror();
    snprintf(buf, n, "%s", e ? e : "unknown dlopen error");
}
#endif

/* ---- the FMU's functions, resolved by name -------------------------------- */

typedef struct {
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2GetVersionTYPE *GetVersion;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2GetRealTYPE *GetReal;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    /* Co-Simulation */
    fmi2SetRealInputDerivativesTYPE *SetRealInputDerivatives;
    fmi2DoStepTYPE *DoStep;
    /* Model Exchange */
    fmi2EnterEventModeTYPE *EnterEventMode;
    fmi2NewDiscreteStatesTYPE *NewDiscreteStates;
    fmi2EnterContinuousTimeModeTYPE *EnterContinuousTimeMode;
    fmi2CompletedIntegratorStepTYPE *CompletedIntegratorStep;
    fmi2SetTimeTYPE *SetTime;
    fmi2SetContinuousStatesTYPE *SetContinuousStates;
    fmi2GetEventIndicatorsTYPE *GetEventIndicators;
    fmi2GetContinuousStatesTYPE *GetContinuousStates;
    fmi2GetDerivativesTYPE *GetDerivatives;
    fmi2GetNominalsOfContinuousStatesTYPE *GetNominalsOfContinuousStates;
} api_t;

static int resolve(library_t lib, const char *name, void **slot) {
    *slot = library_symbol(lib, name);
    if (*slot == NULL) {
        fprintf(stderr, "fmi_driver: the binary does not export %s\n", name);
        return 1;
    }
    return 0;
}

#define RESOLVE(field) missing += resolve(lib, "fmi2" #field, (void **)&api->field)

static int load_common(library_t lib, api_t *api) {
    int missing = 0;
    RESOLVE(GetTypesPlatform);
    RESOLVE(GetVersion);
    RESOLVE(Instantiate);
    RESOLVE(FreeInstance);
    RESOLVE(SetupExperiment);
    RESOLVE(EnterInitializationMode);
    RESOLVE(ExitInitializationMode);
    RESOLVE(Terminate);
    RESOLVE(GetReal);
    RESOLVE(SetReal);
    RESOLVE(SetInteger);
    RESOLVE(SetBoolean);
    RESOLVE(GetFMUstate);
    RESOLVE(SetFMUstate);
    RESOLVE(FreeFMUstate);
    RESOLVE(SerializedFMUstateSize);
    RESOLVE(SerializeFMUstate);
    RESOLVE(DeSerializeFMUstate);
    return missing;
}

static int load_cs(library_t lib, api_t *api) {
    int missing = 0;
    RESOLVE(SetRealInputDerivatives);
    RESOLVE(DoStep);
    return missing;
}

static int load_me(library_t lib, api_t *api) {
    int missing = 0;
    RESOLVE(EnterEventMode);
    RESOLVE(NewDiscreteStates);
    RESOLVE(EnterContinuousTimeMode);
    RESOLVE(CompletedIntegratorStep);
    RESOLVE(SetTime);
    RESOLVE(SetContinuousStates);
    RESOLVE(GetEventIndicators);
    RESOLVE(GetContinuousStates);
    RESOLVE(GetDerivatives);
    RESOLVE(GetNominalsOfContinuousStates);
    return missing;
}

/* ---- the scenario ---------------------------------------------------------- */

#define MAX_VARS 256

typedef struct {
    fmi2ValueReference vr;
    double value, rate;
} input_t;

typedef struct {
    char guid[128];
    fmi2Type type;
    double tolerance, start, stop, step;
    size_t n_real, n_int, n_bool, n_in, n_out;
    fmi2ValueReference real_vr[MAX_VARS], int_vr[MAX_VARS], bool_vr[MAX_VARS], out_vr[MAX_VARS];
    fmi2Real real_val[MAX_VARS];
    fmi2Integer int_val[MAX_VARS];
    fmi2Boolean bool_val[MAX_VARS];
    input_t in[MAX_VARS];
    char out_name[MAX_VARS][64];
    long checkpoint;
    long nx, nz, substeps; /* Model Exchange */
} scenario_t;

static int parse_bits(const char *s, double *out) {
    char *end = NULL;
    unsigned long long bits = strtoull(s, &end, 16);
    if (end == s || *end != '\0' || strlen(s) != 16) return 1;
    uint64_t b = (uint64_t)bits;
    memcpy(out, &b, sizeof *out);
    return 0;
}

static int parse_vr(const char *s, fmi2ValueReference *out) {
    char *end = NULL;
    unsigned long v = strtoul(s, &end, 10);
    if (end == s || *end != '\0') return 1;
    *out = (fmi2ValueReference)v;
    return 0;
}

static int read_scenario(const char *path, scenario_t *sc) {
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        fprintf(stderr, "fmi_driver: cannot open the scenario %s\n", path);
        return 2;
    }
    memset(sc, 0, sizeof *sc);
    sc->type = fmi2CoSimulation;
    sc->checkpoint = -1;
    char line[512];
    int lineno = 0, bad = 0;
    while (!bad && fgets(line, sizeof line, f)) {
        lineno++;
        char *hash = strchr(line, '#');
        if (hash) *hash = '\0';
        char *w[4] = {0};
        int n = 0;
        for (char *tok = strtok(line, " \t\r\n"); tok && n < 4; tok = strtok(NULL, " \t\r\n"))
            w[n++] = tok;
        if (n == 0) continue;
        const char *k = w[0];
        if (!strcmp(k, "guid") && n == 2) {
            bad = strlen(w[1]) >= sizeof sc->guid;
            if (!bad) strcpy(sc->guid, w[1]);
        } else if (!strcmp(k, "type") && n == 2) {
            if (!strcmp(w[1], "cs")) sc->type = fmi2CoSimulation;
            else if (!strcmp(w[1], "me")) sc->type = fmi2ModelExchange;
            else bad = 1;
        } else if (!strcmp(k, "tolerance") && n == 2) bad = parse_bits(w[1], &sc->tolerance);
        else if (!strcmp(k, "start") && n == 2) bad = parse_bits(w[1], &sc->start);
        else if (!strcmp(k, "stop") && n == 2) bad = parse_bits(w[1], &sc->stop);
        else if (!strcmp(k, "step") && n == 2) bad = parse_bits(w[1], &sc->step);
        else if (!strcmp(k, "real") && n == 3 && sc->n_real < MAX_VARS) {
            bad = parse_vr(w[1], &sc->real_vr[sc->n_real]) ||
                  parse_bits(w[2], &sc->real_val[sc->n_real]);
            sc->n_real++;
        } else if (!strcmp(k, "integer") && n == 3 && sc->n_int < MAX_VARS) {
            bad = parse_vr(w[1], &sc->int_vr[sc->n_int]);
            sc->int_val[sc->n_int++] = (fmi2Integer)strtol(w[2], NULL, 10);
        } else if (!strcmp(k, "boolean") && n == 3 && sc->n_bool < MAX_VARS) {
            bad = parse_vr(w[1], &sc->bool_vr[sc->n_bool]);
            sc->bool_val[sc->n_bool++] = strcmp(w[2], "0") ? fmi2True : fmi2False;
        } else if (!strcmp(k, "input") && n == 4 && sc->n_in < MAX_VARS) {
            input_t *in = &sc->in[sc->n_in++];
            bad = parse_vr(w[1], &in->vr) || parse_bits(w[2], &in->value) ||
                  parse_bits(w[3], &in->rate);
        } else if (!strcmp(k, "output") && n == 3 && sc->n_out < MAX_VARS) {
            bad = parse_vr(w[1], &sc->out_vr[sc->n_out]) ||
                  strlen(w[2]) >= sizeof sc->out_name[0];
            if (!bad) strcpy(sc->out_name[sc->n_out], w[2]);
            sc->n_out++;
        } else if (!strcmp(k, "checkpoint") && n == 2) sc->checkpoint = strtol(w[1], NULL, 10);
        else if (!strcmp(k, "states") && n == 2) sc->nx = strtol(w[1], NULL, 10);
        else if (!strcmp(k, "indicators") && n == 2) sc->nz = strtol(w[1], NULL, 10);
        else if (!strcmp(k, "substeps") && n == 2) sc->substeps = strtol(w[1], NULL, 10);
        else bad = 1;
    }
    fclose(f);
    if (bad) {
        fprintf(stderr, "fmi_driver: %s:%d: not a valid statement\n", path, lineno);
        return 2;
    }
    if (sc->guid[0] == '\0' || !(sc->step > 0.0) || !(sc->stop > sc->start) || sc->n_out == 0) {
        fprintf(stderr, "fmi_driver: %s needs guid, step > 0, stop > start and an output\n", path);
        return 2;
    }
    if (sc->type == fmi2ModelExchange && (sc->nx < 1 || sc->nz < 0 || sc->substeps < 1)) {
        fprintf(stderr, "fmi_driver: %s: Model Exchange needs states >= 1, indicators >= 0 and "
                "substeps >= 1\n", path);
        return 2;
    }
    return 0;
}

/* ---- running ----------------------------------------------------------------- */

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    fprintf(stderr, "[%s] %s (status %d): ", category ? category : "", instance ? instance : "",
            (int)status);
    vfprintf(stderr, message, args);
    fprintf(stderr, "\n");
    va_end(args);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

#define CHECK(call)                                                                   \
    do {                                                                              \
        fmi2Status s_ = (call);                                                       \
        if (s_ != fmi2OK) {                                                           \
            fprintf(stderr, "fmi_driver: %s returned status %d\n", #call, (int)s_); \
            return 1;                                                                 \
        }                                                                             \
    } while (0)

/* The number of steps from start to stop, the last one possibly shorter. */
static long step_count(const scenario_t *sc) {
    double n = (sc->stop - sc->start) / sc->step;
    long k = (long)n;
    return (n - (double)k > 1e-9) ? k + 1 : k;
}

static double step_time(const scenario_t *sc, long k) {
    double t = sc->start + (double)k * sc->step;
    return t < sc->stop ? t : sc->stop;
}

#define MAX_EVENTS 1000

/* One run of a scenario: the FMU, and for Model Exchange the importer's own
 * integrator state. */
typedef struct run run_t;
struct run {
    const api_t *api;
    fmi2Component c;
    const scenario_t *sc;
    /* Steps k0..k1-1 from the current state, each row of outputs written
     * into rows[(k + 1) * n_out ...]. */
    int (*steps)(run_t *r, long k0, long k1, double *rows);
    /* After fmi2SetFMUstate at communication point k: re-reads what the
     * importer keeps beside the FMU (ME: time, states, indicators). */
    int (*restored)(run_t *r, long k);
    /* Model Exchange */
    size_t nx, nz;
    double t;
    double *x, *xs, *der[4], *z, *zprev;
    int recording; /* events are recorded in the first run, not in replays */
    size_t n_events;
    double event_t[MAX_EVENTS];
    char event_what[MAX_EVENTS][96];
};

/* The inputs' values at communication point k. */
static void input_values(const scenario_t *sc, long k, fmi2ValueReference *vr, fmi2Real *value) {
    double t = step_time(sc, k);
    for (size_t i = 0; i < sc->n_in; i++) {
        vr[i] = sc->in[i].vr;
        value[i] = sc->in[i].value + sc->in[i].rate * (t - sc->start);
    }
}

static int cs_steps(run_t *r, long k0, long k1, double *rows) {
    const api_t *api = r->api;
    const scenario_t *sc = r->sc;
    fmi2Component c = r->c;
    fmi2Integer order[MAX_VARS];
    fmi2Real value[MAX_VARS], rate[MAX_VARS];
    fmi2ValueReference vr[MAX_VARS];
    for (size_t i = 0; i < sc->n_in; i++) {
        order[i] = 1;
        rate[i] = sc->in[i].rate;
    }
    for (long k = k0; k < k1; k++) {
        double t = step_time(sc, k), h = step_time(sc, k + 1) - t;
        input_values(sc, k, vr, value);
        if (sc->n_in > 0) {
            CHECK(api->SetReal(c, vr, sc->n_in, value));
            CHECK(api->SetRealInputDerivatives(c, vr, sc->n_in, order, rate));
        }
        fmi2Status s = api->DoStep(c, t, h, fmi2True);
        if (s != fmi2OK) {
            fprintf(stderr, "fmi_driver: fmi2DoStep at t = %.17g returned status %d\n", t, (int)s);
            return 1;
        }
        CHECK(api->GetReal(c, sc->out_vr, sc->n_out, rows + (size_t)(k + 1) * sc->n_out));
    }
    return 0;
}

/* ---- Model Exchange: the importer's side ----------------------------------- */

/* Status OK, or a warning the FMU has logged (a slack episode begins). */
#define CHECK_WARN(call)                                                              \
    do {                                                                              \
        fmi2Status s_ = (call);                                                       \
        if (s_ != fmi2OK && s_ != fmi2Warning) {                                      \
            fprintf(stderr, "fmi_driver: %s returned status %d at t = %.17g\n", #call, \
                    (int)s_, r->t);                                                   \
            return 1;                                                                 \
        }                                                                             \
    } while (0)

/* Event Mode: fmi2NewDiscreteStates until nothing changes, then back to
 * Continuous-Time Mode with the indicators of the new mode. */
static int me_event_iteration(run_t *r) {
    const api_t *api = r->api;
    fmi2EventInfo info;
    int passes = 0;
    do {
        if (++passes > 100) {
            fprintf(stderr, "fmi_driver: the event iteration at t = %.17g does not end\n", r->t);
            return 1;
        }
        memset(&info, 0, sizeof info);
        CHECK_WARN(api->NewDiscreteStates(r->c, &info));
        if (info.terminateSimulation) {
            fprintf(stderr, "fmi_driver: the FMU ended the simulation at t = %.17g\n", r->t);
            return 1;
        }
    } while (info.newDiscreteStatesNeeded);
    if (info.nextEventTimeDefined) {
        /* This driver locates state events only. */
        fprintf(stderr, "fmi_driver: the FMU asks for a time event at t = %.17g\n",
                info.nextEventTime);
        return 1;
    }
    CHECK(api->EnterContinuousTimeMode(r->c));
    if (info.valuesOfContinuousStatesChanged)
        CHECK(api->GetContinuousStates(r->c, r->x, r->nx));
    if (r->nz) CHECK(api->GetEventIndicators(r->c, r->zprev, r->nz));
    return 0;
}

static int me_derivatives(run_t *r, double t, const double *x, double *dx) {
    const api_t *api = r->api;
    CHECK(api->SetTime(r->c, t));
    CHECK(api->SetContinuousStates(r->c, x, r->nx));
    CHECK(api->GetDerivatives(r->c, dx, r->nx));
    return 0;
}

/* One classical RK4 step from r->t to t1, then the importer's event check. */
static int me_step(run_t *r, double t1) {
    const api_t *api = r->api;
    size_t nx = r->nx, i;
    double t0 = r->t, h = t1 - t0, hh = 0.5 * h, tm = t0 + hh;
    double *x = r->x, *xs = r->xs, **k = r->der;
    if (me_derivatives(r, t0, x, k[0])) return 1;
    for (i = 0; i < nx; i++) xs[i] = x[i] + hh * k[0][i];
    if (me_derivatives(r, tm, xs, k[1])) return 1;
    for (i = 0; i < nx; i++) xs[i] = x[i] + hh * k[1][i];
    if (me_derivatives(r, tm, xs, k[2])) return 1;
    for (i = 0; i < nx; i++) xs[i] = x[i] + h * k[2][i];
    if (me_derivatives(r, t1, xs, k[3])) return 1;
    for (i = 0; i < nx; i++)
        x[i] += (h / 6.0) * (k[0][i] + 2.0 * (k[1][i] + k[2][i]) + k[3][i]);
    r->t = t1;
    CHECK(api->SetTime(r->c, t1));
    CHECK(api->SetContinuousStates(r->c, x, nx));
    if (r->nz) CHECK(api->GetEventIndicators(r->c, r->z, r->nz));
    fmi2Boolean enter = fmi2False, terminate = fmi2False;
    CHECK_WARN(api->CompletedIntegratorStep(r->c, fmi2True, &enter, &terminate));
    if (terminate) {
        fprintf(stderr, "fmi_driver: the FMU ended the simulation at t = %.17g\n", t1);
        return 1;
    }
    /* The domains of an indicator are z > 0 and z <= 0 (section 3.1). */
    char what[96] = "";
    size_t len = 0;
    for (i = 0; i < r->nz; i++) {
        if ((r->z[i] > 0.0) != (r->zprev[i] > 0.0) && len + 12 < sizeof what)
            len += (size_t)snprintf(what + len, sizeof what - len, "%sz%zu", len ? "," : "", i);
    }
    if (enter && len + 12 < sizeof what)
        len += (size_t)snprintf(what + len, sizeof what - len, "%sstep", len ? "," : "");
    if (len == 0) {
        memcpy(r->zprev, r->z, r->nz * sizeof(double));
        return 0;
    }
    if (r->recording && r->n_events < MAX_EVENTS) {
        r->event_t[r->n_events] = t1;
        strcpy(r->event_what[r->n_events++], what);
    }
    CHECK(api->EnterEventMode(r->c));
    return me_event_iteration(r);
}

/* Inputs held over each communication step, `substeps` RK4 steps in it. */
static int me_steps(run_t *r, long k0, long k1, double *rows) {
    const api_t *api = r->api;
    const scenario_t *sc = r->sc;
    fmi2ValueReference vr[MAX_VARS];
    fmi2Real value[MAX_VARS];
    for (long k = k0; k < k1; k++) {
        double t0 = step_time(sc, k), t1 = step_time(sc, k + 1);
        input_values(sc, k, vr, value);
        if (sc->n_in > 0) CHECK(api->SetReal(r->c, vr, sc->n_in, value));
        for (long j = 1; j <= sc->substeps; j++) {
            /* From the step's ends, so that no rounding accumulates over steps. */
            double tj = j == sc->substeps
                            ? t1
                            : t0 + (t1 - t0) * ((double)j / (double)sc->substeps);
            if (me_step(r, tj)) return 1;
        }
        CHECK(api->GetReal(r->c, sc->out_vr, sc->n_out, rows + (size_t)(k + 1) * sc->n_out));
    }
    return 0;
}

static int me_restored(run_t *r, long k) {
    const api_t *api = r->api;
    r->t = step_time(r->sc, k);
    CHECK(api->GetContinuousStates(r->c, r->x, r->nx));
    if (r->nz) CHECK(api->GetEventIndicators(r->c, r->zprev, r->nz));
    return 0;
}

/* After fmi2ExitInitializationMode (the FMU is in Event Mode): the event
 * iteration, the start states, their nominals, the indicators. */
static int me_start(run_t *r) {
    const api_t *api = r->api;
    size_t nx = r->nx, nz = r->nz;
    double *block = calloc(6 * nx + 2 * nz + 1, sizeof(double));
    if (!block) return 1;
    r->x = block;
    r->xs = block + nx;
    for (int s = 0; s < 4; s++) r->der[s] = block + (size_t)(2 + s) * nx;
    r->z = block + 6 * nx;
    r->zprev = r->z + nz;
    r->t = r->sc->start;
    if (me_event_iteration(r)) return 1;
    CHECK(api->GetContinuousStates(r->c, r->x, nx));
    CHECK(api->GetNominalsOfContinuousStates(r->c, r->xs, nx));
    for (size_t i = 0; i < nx; i++) {
        if (!(r->xs[i] > 0.0 && r->xs[i] < 1e300)) {
            fprintf(stderr, "fmi_driver: nominal of state %zu is %.17g\n", i, r->xs[i]);
            return 1;
        }
    }
    return 0;
}

/* ---- the whole sequence ------------------------------------------------------ */

/* Restores `state` and replays steps checkpoint..n: every row must equal the
 * first run's bit for bit (same binary, same state, same inputs). */
static int replay(run_t *r, fmi2FMUstate state, const double *rows, double *again, long n,
                  const char *how, size_t bytes) {
    const scenario_t *sc = r->sc;
    long k0 = sc->checkpoint;
    CHECK(r->api->SetFMUstate(r->c, state));
    if (r->restored && r->restored(r, k0)) return 1;
    if (r->steps(r, k0, n, again)) return 1;
    size_t from = (size_t)(k0 + 1) * sc->n_out, to = (size_t)(n + 1) * sc->n_out;
    for (size_t i = from; i < to; i++) {
        if (memcmp(&rows[i], &again[i], sizeof(double)) != 0) {
            fprintf(stderr, "fmi_driver: replay after %s differs at row %zu, %s: %.17g vs %.17g\n",
                    how, i / sc->n_out, sc->out_name[i % sc->n_out], rows[i], again[i]);
            return 1;
        }
    }
    printf("replay %s: %ld steps from step %ld identical", how, n - k0, k0);
    if (bytes) printf(", %zu bytes", bytes);
    printf("\n");
    return 0;
}

static int run_scenario(run_t *r) {
    const api_t *api = r->api;
    const scenario_t *sc = r->sc;
    fmi2Component c = r->c;
    long n = step_count(sc);
    double *rows = calloc((size_t)(n + 1) * sc->n_out, sizeof(double));
    double *again = calloc((size_t)(n + 1) * sc->n_out, sizeof(double));
    if (!rows || !again) return 1;
    fmi2ValueReference in_vr[MAX_VARS];
    fmi2Real in_val[MAX_VARS];
    input_values(sc, 0, in_vr, in_val);
    CHECK(api->SetupExperiment(c, fmi2True, sc->tolerance, sc->start, fmi2True, sc->stop));
    if (sc->n_real) CHECK(api->SetReal(c, sc->real_vr, sc->n_real, sc->real_val));
    if (sc->n_int) CHECK(api->SetInteger(c, sc->int_vr, sc->n_int, sc->int_val));
    if (sc->n_bool) CHECK(api->SetBoolean(c, sc->bool_vr, sc->n_bool, sc->bool_val));
    if (sc->n_in) CHECK(api->SetReal(c, in_vr, sc->n_in, in_val));
    CHECK(api->EnterInitializationMode(c));
    CHECK(api->ExitInitializationMode(c));
    if (sc->type == fmi2ModelExchange && me_start(r)) return 1;
    CHECK(api->GetReal(c, sc->out_vr, sc->n_out, rows));

    long k0 = (sc->checkpoint >= 0 && sc->checkpoint < n) ? sc->checkpoint : -1;
    fmi2FMUstate saved = NULL, restored = NULL;
    char *bytes = NULL;
    size_t size = 0;
    r->recording = 1;
    if (r->steps(r, 0, k0 < 0 ? n : k0, rows)) return 1;
    if (k0 >= 0) {
        CHECK(api->GetFMUstate(c, &saved));
        CHECK(api->SerializedFMUstateSize(c, saved, &size));
        bytes = malloc(size ? size : 1);
        if (!bytes) return 1;
        CHECK(api->SerializeFMUstate(c, saved, (fmi2Byte *)bytes, size));
        if (r->steps(r, k0, n, rows)) return 1;
    }
    r->recording = 0;

    printf("time");
    for (size_t j = 0; j < sc->n_out; j++) printf(",%s", sc->out_name[j]);
    printf("\n");
    for (long k = 0; k <= n; k++) {
        printf("%.17g", step_time(sc, k));
        for (size_t j = 0; j < sc->n_out; j++) printf(",%.17g", rows[(size_t)k * sc->n_out + j]);
        printf("\n");
    }
    for (size_t e = 0; e < r->n_events; e++)
        printf("event %.17g %s\n", r->event_t[e], r->event_what[e]);

    if (k0 >= 0) {
        if (replay(r, saved, rows, again, n, "fmi2SetFMUstate", 0)) return 1;
        CHECK(api->DeSerializeFMUstate(c, (const fmi2Byte *)bytes, size, &restored));
        if (replay(r, restored, rows, again, n, "fmi2DeSerializeFMUstate", size)) return 1;
        CHECK(api->FreeFMUstate(c, &saved));
        CHECK(api->FreeFMUstate(c, &restored));
    }
    CHECK(api->Terminate(c));
    free(bytes);
    free(rows);
    free(again);
    free(r->x);
    return 0;
}

static int open_api(const char *binary, fmi2Type type, library_t *lib, api_t *api) {
    *lib = library_open(binary);
    if (*lib == NULL) {
        char why[512];
        library_error(why, sizeof why);
        fprintf(stderr, "fmi_driver: cannot load %s: %s\n", binary, why);
        return 1;
    }
    memset(api, 0, sizeof *api);
    int missing = load_common(*lib, api);
    missing += type == fmi2CoSimulation ? load_cs(*lib, api) : load_me(*lib, api);
    if (missing) return 1;
    if (strcmp(api->GetTypesPlatform(), fmi2TypesPlatform) != 0 ||
        strcmp(api->GetVersion(), "2.0") != 0) {
        fprintf(stderr, "fmi_driver: types platform %s, version %s: expected %s, 2.0\n",
                api->GetTypesPlatform(), api->GetVersion(), fmi2TypesPlatform);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv) {
    int only_instantiate = argc == 5 && !strcmp(argv[1], "--instantiate");
    if (argc != 4 && !only_instantiate) {
        fprintf(stderr,
                "usage: fmi_driver <binary> <resource URI> <scenario file>\n"
                "       fmi_driver --instantiate <binary> <resource URI> <GUID>\n");
        return 2;
    }
    const char *binary = argv[1 + only_instantiate], *uri = argv[2 + only_instantiate];
    static scenario_t sc;
    if (only_instantiate) {
        memset(&sc, 0, sizeof sc);
        sc.type = fmi2CoSimulation;
        if (strlen(argv[4]) >= sizeof sc.guid) return 2;
        strcpy(sc.guid, argv[4]);
    } else {
        int rc = read_scenario(argv[3], &sc);
        if (rc) return rc;
    }
    library_t lib;
    api_t api;
    if (open_api(binary, sc.type, &lib, &api)) return 1;
    fmi2Component c =
        api.Instantiate("fmi_driver", sc.type, sc.guid, uri, &callbacks, fmi2False, fmi2False);
    if (c == NULL) {
        fprintf(stderr, "fmi_driver: fmi2Instantiate returned NULL for %s\n", uri);
        return 1;
    }
    static run_t run;
    run.api = &api;
    run.c = c;
    run.sc = &sc;
    run.nx = (size_t)sc.nx;
    run.nz = (size_t)sc.nz;
    run.steps = sc.type == fmi2CoSimulation ? cs_steps : me_steps;
    run.restored = sc.type == fmi2CoSimulation ? NULL : me_restored;
    int rc = only_instantiate ? 0 : run_scenario(&run);
    if (only_instantiate) printf("instantiated %s\n", uri);
    api.FreeInstance(c);
    library_close(lib);
    return rc;
}
