/* A variadic fmi2CallbackLogger for the Rust tests (stable Rust cannot
 * define a variadic function): formats the message and hands it to the
 * sink stored in the component environment. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*log_sink)(void *ctx, const char *instance, unsigned int status,
                         const char *category, const char *message);

struct capture_env {
    log_sink sink;
    void *ctx;
};

void capture_logger(void *env, const char *instance, unsigned int status,
                    const char *category, const char *format, ...) {
    struct capture_env *e = (struct capture_env *)env;
    va_list args;
    va_start(args, format);
    int n = vsnprintf(NULL, 0, format, args);
    va_end(args);
    if (n < 0 || e == NULL || e->sink == NULL) {
        return;
    }
    char *buffer = malloc((size_t)n + 1);
    if (buffer == NULL) {
        return;
    }
    va_start(args, format);
    vsnprintf(buffer, (size_t)n + 1, format, args);
    va_end(args);
    e->sink(e->ctx, instance ? instance : "", status, category ? category : "", buffer);
    free(buffer);
}
