/* A C importer of the FMI 3.0 FMUs (docs/fmi3.md): for the unpacked FMU in
 * DIR (modelDescription.xml, binaries/, resources/) it loads the binary
 * LIB, then runs Co-Simulation (instantiate, Configuration Mode, initialize,
 * 10 steps with a disturbance, the span[1].w array, an FMU state taken,
 * serialized and set back, terminate, reset, free) and Model Exchange
 * (initialize, event update, continuous-time mode, derivatives, a
 * completed step, free). It prints every value it read as hex bits, so
 * that two platforms' runs compare with diff, and exits 1 on any status
 * other than OK/Warning. Builds for Linux (dlopen) and Windows
 * (LoadLibrary: mingw-w64, run under Wine).
 *   smoke3 DIR LIB */
#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdint.h>
#include "fmi3Functions.h"

static char *xml;

/* The value of attribute ATTR of the element whose name is NAME (or the
 * root's when NAME is NULL), as text. */
static const char *attr(const char *name, const char *a, char *buf, size_t n) {
    const char *at = xml;
    if (name) {
        char key[256];
        snprintf(key, sizeof key, "name=\"%s\"", name);
        at = strstr(xml, key);
        if (!at) { fprintf(stderr, "no variable %s\n", name); exit(1); }
        while (at > xml && *at != '<') at--;
    }
    char key[64];
    snprintf(key, sizeof key, " %s=\"", a);
    const char *v = strstr(at, key);
    if (!v) { fprintf(stderr, "no %s on %s\n", a, name ? name : "root"); exit(1); }
    v += strlen(key);
    size_t len = strcspn(v, "\"");
    if (len >= n) len = n - 1;
    memcpy(buf, v, len);
    buf[len] = 0;
    return buf;
}

static unsigned vr_of(const char *name) {
    char b[32];
    return (unsigned)strtoul(attr(name, "valueReference", b, sizeof b), NULL, 10);
}

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    if (status >= fmi3Error) fprintf(stderr, "[%s] %s\n", category, message);
}

static int failed = 0;
#define CHECK(call) do { fmi3Status s_ = (call); \
    if (s_ > fmi3Warning) { fprintf(stderr, "%s: status %d\n", #call, s_); failed = 1; } } while (0)

static void bits(const char *what, const double *x, size_t n) {
    printf("%s", what);
    for (size_t i = 0; i < n; i++) {
        uint64_t u;
        memcpy(&u, &x[i], 8);
        printf(" %016llx", (unsigned long long)u);
    }
    printf("\n");
}

#ifdef _WIN32
#define SYMBOL(lib, name) ((void *)GetProcAddress((HMODULE)(lib), name))
#else
#define SYMBOL(lib, name) dlsym(lib, name)
#endif
#define LOAD(f) f##TYPE *f = (f##TYPE *)SYMBOL(lib, #f); \
    if (!f) { fprintf(stderr, "missing %s\n", #f); return 1; }

int main(int argc, char **argv) {
    if (argc != 3) { fprintf(stderr, "usage: smoke3 DIR LIB\n"); return 2; }
    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", argv[1]);
    FILE *f = fopen(path, "rb");
    if (!f) { perror(path); return 1; }
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    xml = malloc((size_t)len + 1);
    if (fread(xml, 1, (size_t)len, f) != (size_t)len) { fclose(f); return 1; }
    xml[len] = 0;
    fclose(f);
#ifdef _WIN32
    void *lib = (void *)LoadLibraryA(argv[2]);
    if (!lib) { fprintf(stderr, "LoadLibrary %s failed (%lu)\n", argv[2], GetLastError()); return 1; }
#else
    void *lib = dlopen(argv[2], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 1; }
#endif
    LOAD(fmi3InstantiateCoSimulation) LOAD(fmi3InstantiateModelExchange)
    LOAD(fmi3EnterConfigurationMode) LOAD(fmi3ExitConfigurationMode)
    LOAD(fmi3EnterInitializationMode) LOAD(fmi3ExitInitializationMode)
    LOAD(fmi3SetFloat64) LOAD(fmi3GetFloat64) LOAD(fmi3SetInt32) LOAD(fmi3GetUInt64)
    LOAD(fmi3DoStep) LOAD(fmi3GetFMUState) LOAD(fmi3SetFMUState) LOAD(fmi3FreeFMUState)
    LOAD(fmi3SerializedFMUStateSize) LOAD(fmi3SerializeFMUState) LOAD(fmi3DeserializeFMUState)
    LOAD(fmi3Terminate) LOAD(fmi3Reset) LOAD(fmi3FreeInstance)
    LOAD(fmi3UpdateDiscreteStates) LOAD(fmi3EnterContinuousTimeMode)
    LOAD(fmi3GetNumberOfContinuousStates) LOAD(fmi3GetContinuousStates)
    LOAD(fmi3SetContinuousStates) LOAD(fmi3GetContinuousStateDerivatives)
    LOAD(fmi3CompletedIntegratorStep) LOAD(fmi3SetTime)
    LOAD(fmi3GetDirectionalDerivative) LOAD(fmi3GetNumberOfVariableDependencies)
    LOAD(fmi3GetVariableDependencies)

    char token[128], resources[4096];
    attr(NULL, "instantiationToken", token, sizeof token);
#ifdef _WIN32
    snprintf(resources, sizeof resources, "%s\\resources\\", argv[1]);
#else
    snprintf(resources, sizeof resources, "%s/resources/", argv[1]);
#endif

    /* Co-Simulation, with the grid set in Configuration Mode. */
    fmi3Instance c = fmi3InstantiateCoSimulation("smoke3", token, resources, fmi3False, fmi3False,
                                                 fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
    if (!c) { fprintf(stderr, "fmi3InstantiateCoSimulation returned NULL\n"); return 1; }
    unsigned n_vr = vr_of("n"), nodes_vr = vr_of("nodes");
    fmi3Int32 n = 20;
    CHECK(fmi3EnterConfigurationMode(c));
    CHECK(fmi3SetInt32(c, &n_vr, 1, &n, 1));
    CHECK(fmi3ExitConfigurationMode(c));
    fmi3UInt64 nodes = 0;
    CHECK(fmi3GetUInt64(c, &nodes_vr, 1, &nodes, 1));
    if (nodes != (fmi3UInt64)n + 1) { fprintf(stderr, "nodes = %llu\n", (unsigned long long)nodes); failed = 1; }
    CHECK(fmi3EnterInitializationMode(c, fmi3True, 1e-6, 0.0, fmi3False, 0.0));
    CHECK(fmi3ExitInitializationMode(c));
    unsigned dist = vr_of("span[1].disturbance"), w = vr_of("span[1].w"), T = vr_of("span[1].T");
    double *profile = calloc(nodes, sizeof(double));
    fmi3FMUState state = NULL;
    double t = 0.0, h = 0.01, first[2] = {0, 0};
    for (int k = 0; k < 10; k++) {
        double u = 1e-4 * k;
        fmi3Boolean event, terminate, early;
        double last;
        CHECK(fmi3SetFloat64(c, &dist, 1, &u, 1));
        CHECK(fmi3DoStep(c, t, h, fmi3True, &event, &terminate, &early, &last));
        t = last;
        double tension;
        CHECK(fmi3GetFloat64(c, &T, 1, &tension, 1));
        bits("T", &tension, 1);
        if (k == 4) CHECK(fmi3GetFMUState(c, &state));
        if (k == 5) first[0] = tension;
    }
    CHECK(fmi3GetFloat64(c, &w, 1, profile, nodes));
    bits("w", profile, nodes);
    /* The array's derivative along the disturbance, serialized (its
       upstream node is the disturbance: 1), and its dependencies. */
    {
        double one = 1.0, *dw = calloc(nodes, sizeof(double));
        CHECK(fmi3GetDirectionalDerivative(c, &w, 1, &dist, 1, &one, 1, dw, nodes));
        if (dw[0] != 1.0) { fprintf(stderr, "d w[1] / d disturbance = %g\n", dw[0]); failed = 1; }
        size_t nd = 0;
        CHECK(fmi3GetNumberOfVariableDependencies(c, w, &nd));
        if (nd == 0) { fprintf(stderr, "span[1].w: no dependencies\n"); failed = 1; }
        size_t *ed = calloc(nd + 1, sizeof(size_t)), *ei = calloc(nd + 1, sizeof(size_t));
        fmi3ValueReference *ind = calloc(nd + 1, sizeof(fmi3ValueReference));
        fmi3DependencyKind *kinds = calloc(nd + 1, sizeof(fmi3DependencyKind));
        CHECK(fmi3GetVariableDependencies(c, w, ed, ind, ei, kinds, nd));
        free(dw);
        free(ed);
        free(ei);
        free(ind);
        free(kinds);
    }
    /* Back to step 5 through a serialized copy: step 6 again, same bits. */
    size_t size = 0;
    CHECK(fmi3SerializedFMUStateSize(c, state, &size));
    fmi3Byte *blob = malloc(size);
    CHECK(fmi3SerializeFMUState(c, state, blob, size));
    fmi3FMUState back = NULL;
    CHECK(fmi3DeserializeFMUState(c, blob, size, &back));
    CHECK(fmi3SetFMUState(c, back));
    {
        double u = 1e-4 * 5, last, tension;
        fmi3Boolean event, terminate, early;
        CHECK(fmi3SetFloat64(c, &dist, 1, &u, 1));
        CHECK(fmi3DoStep(c, 0.05, h, fmi3True, &event, &terminate, &early, &last));
        CHECK(fmi3GetFloat64(c, &T, 1, &tension, 1));
        first[1] = tension;
        if (memcmp(&first[0], &first[1], 8) != 0) { fprintf(stderr, "state: a different step\n"); failed = 1; }
    }
    CHECK(fmi3FreeFMUState(c, &state));
    CHECK(fmi3FreeFMUState(c, &back));
    free(blob);
    CHECK(fmi3Terminate(c));
    CHECK(fmi3Reset(c));
    fmi3FreeInstance(c);
    free(profile);

    /* Model Exchange: one explicit Euler step of 1 ms. */
    fmi3Instance m = fmi3InstantiateModelExchange("smoke3-me", token, resources, fmi3False, fmi3False,
                                                  NULL, logger);
    if (!m) { fprintf(stderr, "fmi3InstantiateModelExchange returned NULL\n"); return 1; }
    CHECK(fmi3EnterInitializationMode(m, fmi3True, 1e-6, 0.0, fmi3False, 0.0));
    CHECK(fmi3ExitInitializationMode(m));
    fmi3Boolean a, b, cc, d, e, enter, term;
    double next;
    CHECK(fmi3UpdateDiscreteStates(m, &a, &b, &cc, &d, &e, &next));
    CHECK(fmi3EnterContinuousTimeMode(m));
    size_t nx = 0;
    CHECK(fmi3GetNumberOfContinuousStates(m, &nx));
    double *x = calloc(nx, sizeof(double)), *dx = calloc(nx, sizeof(double));
    CHECK(fmi3GetContinuousStates(m, x, nx));
    CHECK(fmi3GetContinuousStateDerivatives(m, dx, nx));
    for (size_t i = 0; i < nx; i++) x[i] += 1e-3 * dx[i];
    CHECK(fmi3SetTime(m, 1e-3));
    CHECK(fmi3SetContinuousStates(m, x, nx));
    CHECK(fmi3CompletedIntegratorStep(m, fmi3True, &enter, &term));
    CHECK(fmi3GetContinuousStateDerivatives(m, dx, nx));
    bits("dx", dx, nx < 8 ? nx : 8);
    CHECK(fmi3Terminate(m));
    fmi3FreeInstance(m);
    free(x);
    free(dx);
    free(xml);
#ifdef _WIN32
    FreeLibrary((HMODULE)lib);
#else
    dlclose(lib);
#endif
    if (!failed) fprintf(stderr, "smoke3: ok\n");
    return failed;
}
