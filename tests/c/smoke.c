/* A minimal importer in C against include/r2r_web.h and the built library:
 * instantiate from a resources folder, initialize, step, read one Real.
 * Usage: smoke <resource URI> <GUID> <value reference> */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "r2r_web.h"

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    fprintf(stderr, "[%s] %s (%d): ", category, instance, (int)status);
    vfprintf(stderr, message, args);
    fprintf(stderr, "\n");
    va_end(args);
}

int main(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: smoke <resource URI> <GUID> <value reference>\n");
        return 2;
    }
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    fmi2Component c = fmi2Instantiate("smoke", fmi2CoSimulation, argv[2], argv[1], &callbacks,
                                      fmi2False, fmi2True);
    if (c == NULL) {
        fprintf(stderr, "fmi2Instantiate returned NULL\n");
        return 1;
    }
    if (fmi2SetupExperiment(c, fmi2True, 1e-6, 0.0, fmi2False, 0.0) != fmi2OK ||
        fmi2EnterInitializationMode(c) != fmi2OK || fmi2ExitInitializationMode(c) != fmi2OK) {
        fprintf(stderr, "initialization failed\n");
        return 1;
    }
    double t = 0.0, h = 0.01;
    for (int k = 0; k < 5; k++) {
        if (fmi2DoStep(c, t, h, fmi2True) != fmi2OK) {
            fprintf(stderr, "fmi2DoStep failed at t = %g\n", t);
            return 1;
        }
        t += h;
    }
    fmi2ValueReference vr = (fmi2ValueReference)atoi(argv[3]);
    fmi2Real value = 0.0;
    if (fmi2GetReal(c, &vr, 1, &value) != fmi2OK) {
        fprintf(stderr, "fmi2GetReal failed\n");
        return 1;
    }
    printf("%s %.17g\n", fmi2GetVersion(), value);
    fmi2Terminate(c);
    fmi2FreeInstance(c);
    return 0;
}
