/*
 * A real-time host for MotionCueing.fmu: a fixed-rate loop (default 1 kHz) that feeds a
 * vehicle manoeuvre to the FMU and reads the platform command, with timing statistics.
 * docs/realtime.md explains the design; tests/python/test_c_host.py builds and runs it.
 *
 *   unzip MotionCueing.fmu -d mc
 *   cc -std=c11 -O2 -Wall -Wextra -o realtime_host realtime_host.c -ldl -lm
 *   ./realtime_host mc [seconds [rate_hz]]
 *
 * Everything that may allocate or block (dlopen, reading modelDescription.xml, instantiation,
 * initialisation, the Riccati design of the optimal washout) happens before the loop. Inside
 * the loop there are only fmi2SetReal, fmi2DoStep, fmi2GetReal/GetBoolean (which allocate
 * nothing, tests/python/test_alloc.py), arithmetic and clock_nanosleep on an absolute
 * deadline, so the period does not drift. The loop prints nothing; statistics are printed
 * after it. Run it with SCHED_FIFO (chrt -f 80 ./realtime_host mc) and locked memory for real
 * use; it tries mlockall and says whether it worked.
 *
 * Output (key value lines): steps, the step-time percentiles and maximum of fmi2DoStep in
 * microseconds, the wake-up latency (how late the loop woke after each deadline), the missed
 * deadlines, and the peak platform surge and pitch (to check the command is sane).
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

/* The FMI 2.0 types, shared by the repository's C hosts. */
#include "../../include/fmi2.h"

/* The FMU calls the logger with the format "%s" (docs/fmi/logging.md). */
static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String format, ...) {
    (void)env;
    va_list ap;
    va_start(ap, format);
    fprintf(stderr, "[%s %d %s] ", name, status, category);
    vfprintf(stderr, format, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static void *symbol(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) {
        fprintf(stderr, "%s not exported: %s\n", name, dlerror());
        exit(2);
    }
    return f;
}

/* The attribute value after `key="` following position p (a scan, enough for the packed
 * description, which build.rs writes one attribute per name). */
static int attribute(const char *p, const char *key, char *out, size_t n) {
    char pat[64];
    snprintf(pat, sizeof pat, "%s=\"", key);
    const char *a = strstr(p, pat);
    if (!a) return 0;
    a += strlen(pat);
    const char *e = strchr(a, '"');
    if (!e || (size_t)(e - a) >= n) return 0;
    memcpy(out, a, (size_t)(e - a));
    out[e - a] = 0;
    return 1;
}

static fmi2ValueReference value_reference(const char *xml, const char *name) {
    char pat[160], vr[32];
    snprintf(pat, sizeof pat, "name=\"%s\"", name);
    const char *p = strstr(xml, pat);
    if (!p || !attribute(p, "valueReference", vr, sizeof vr)) {
        fprintf(stderr, "no variable %s in modelDescription.xml\n", name);
        exit(2);
    }
    return (fmi2ValueReference)strtoul(vr, NULL, 10);
}

static double seconds(const struct timespec *t) { return (double)t->tv_sec + 1e-9 * (double)t->tv_nsec; }

static int compare(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The vehicle manoeuvre: a 2 m/s² ramp-step-ramp forward (scenario rampStepRamp2 of
 * docs/interface.md, repeated every 20 s) and a 0.2 Hz weave in yaw. */
static void vehicle(double t, double u[4]) {
    double s = fmod(t, 20.0);
    double ax = s < 1 ? 0 : s < 2 ? 2 * (s - 1) : s < 6 ? 2 : s < 7 ? 2 * (7 - s) : 0;
    u[0] = ax;                                /* vehicle.acceleration.x, m/s² */
    u[1] = 1.5 * sin(2 * M_PI * 0.2 * t);     /* vehicle.acceleration.y, m/s² */
    u[2] = 0.0;                               /* vehicle.acceleration.z, m/s² */
    u[3] = 0.1 * sin(2 * M_PI * 0.2 * t);     /* vehicle.angularVelocity.z, rad/s */
}

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: %s UNZIPPED_FMU_DIR [seconds [rate_hz]]\n", argv[0]);
        return 2;
    }
    const char *dir = argv[1];
    double duration = argc > 2 ? atof(argv[2]) : 10.0;
    double rate = argc > 3 ? atof(argv[3]) : 1000.0;
    if (!(duration > 0) || !(rate > 0) || rate > 100000) {
        fprintf(stderr, "seconds and rate_hz must be positive (rate at most 100 kHz)\n");
        return 2;
    }
    long n = (long)(duration * rate + 0.5);
    double h = 1.0 / rate;

    /* --- setup: everything that may allocate or block --- */
    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    FILE *f = fopen(path, "rb");
    if (!f) { perror(path); return 2; }
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    rewind(f);
    char *xml = malloc((size_t)size + 1);
    if (!xml || fread(xml, 1, (size_t)size, f) != (size_t)size) { fprintf(stderr, "cannot read %s\n", path); return 2; }
    xml[size] = 0;
    fclose(f);
    char guid[128];
    if (!attribute(strstr(xml, "<fmiModelDescription"), "guid", guid, sizeof guid)) { fprintf(stderr, "no guid\n"); return 2; }
    const fmi2ValueReference in_vr[4] = {
        value_reference(xml, "vehicle.acceleration.x"), value_reference(xml, "vehicle.acceleration.y"),
        value_reference(xml, "vehicle.acceleration.z"), value_reference(xml, "vehicle.angularVelocity.z")};
    const fmi2ValueReference out_vr[2] = {value_reference(xml, "platform.surge"), value_reference(xml, "platform.pitch")};
    const fmi2ValueReference limited_vr = value_reference(xml, "status.limited");
    free(xml);

    snprintf(path, sizeof path, "%s/binaries/linux64/MotionCueing.so", dir);
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "dlopen: %s\n", dlerror()); return 2; }
    fmi2InstantiateTYPE *instantiate = (fmi2InstantiateTYPE *)symbol(lib, "fmi2Instantiate");
    fmi2SetupExperimentTYPE *setup = (fmi2SetupExperimentTYPE *)symbol(lib, "fmi2SetupExperiment");
    fmi2EnterInitializationModeTYPE *enter =
        (fmi2EnterInitializationModeTYPE *)symbol(lib, "fmi2EnterInitializationMode");
    fmi2ExitInitializationModeTYPE *exit_init =
        (fmi2ExitInitializationModeTYPE *)symbol(lib, "fmi2ExitInitializationMode");
    fmi2TerminateTYPE *terminate = (fmi2TerminateTYPE *)symbol(lib, "fmi2Terminate");
    fmi2FreeInstanceTYPE *free_instance = (fmi2FreeInstanceTYPE *)symbol(lib, "fmi2FreeInstance");
    fmi2SetRealTYPE *set_real = (fmi2SetRealTYPE *)symbol(lib, "fmi2SetReal");
    fmi2GetRealTYPE *get_real = (fmi2GetRealTYPE *)symbol(lib, "fmi2GetReal");
    fmi2GetBooleanTYPE *get_boolean = (fmi2GetBooleanTYPE *)symbol(lib, "fmi2GetBoolean");
    fmi2DoStepTYPE *do_step = (fmi2DoStepTYPE *)symbol(lib, "fmi2DoStep");

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    snprintf(path, sizeof path, "file://%s/resources", dir);
    fmi2Component c = instantiate("realtime", fmi2CoSimulation, guid, path, &callbacks, 0, 0);
    if (!c) { fprintf(stderr, "fmi2Instantiate failed\n"); return 1; }
    double u[4];
    vehicle(0.0, u);
    if (setup(c, 0, 0.0, 0.0, 0, 0.0) != fmi2OK || enter(c) != fmi2OK
        || set_real(c, in_vr, 4, u) != fmi2OK /* initial inputs: the observers start in their equilibrium */
        || exit_init(c) != fmi2OK) {
        fprintf(stderr, "initialisation failed\n");
        return 1;
    }
    double *step_us = malloc((size_t)n * sizeof *step_us);
    double *late_us = malloc((size_t)n * sizeof *late_us);
    if (!step_us || !late_us) { fprintf(stderr, "out of memory\n"); return 1; }
    memset(step_us, 0, (size_t)n * sizeof *step_us); /* touch the pages before the loop */
    memset(late_us, 0, (size_t)n * sizeof *late_us);
    int locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;

    /* --- the loop: no allocation, no I/O --- */
    double peak_surge = 0, peak_pitch = 0;
    long missed = 0, limited_steps = 0, errors = 0;
    struct timespec next, now, t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &next);
    long period_ns = (long)(1e9 * h + 0.5);
    for (long k = 0; k < n; k++) {
        next.tv_nsec += period_ns;
        while (next.tv_nsec >= 1000000000L) { next.tv_nsec -= 1000000000L; next.tv_sec++; }
        double t = (double)k * h;
        vehicle(t, u);
        clock_gettime(CLOCK_MONOTONIC, &t0);
        if (set_real(c, in_vr, 4, u) > fmi2Warning) errors++;
        if (do_step(c, t, h, 1) != fmi2OK) errors++;
        double y[2];
        fmi2Boolean limited = 0;
        if (get_real(c, out_vr, 2, y) != fmi2OK || get_boolean(c, &limited_vr, 1, &limited) != fmi2OK) errors++;
        clock_gettime(CLOCK_MONOTONIC, &t1);
        step_us[k] = 1e6 * (seconds(&t1) - seconds(&t0));
        if (fabs(y[0]) > peak_surge) peak_surge = fabs(y[0]);
        if (fabs(y[1]) > peak_pitch) peak_pitch = fabs(y[1]);
        limited_steps += limited != 0;
        /* here a real host sends y to the motion system */
        if (seconds(&t1) > seconds(&next)) { missed++; late_us[k] = 0; continue; }
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, NULL);
        clock_gettime(CLOCK_MONOTONIC, &now);
        late_us[k] = 1e6 * (seconds(&now) - seconds(&next));
    }

    /* --- after the loop: statistics --- */
    terminate(c);
    free_instance(c);
    qsort(step_us, (size_t)n, sizeof *step_us, compare);
    qsort(late_us, (size_t)n, sizeof *late_us, compare);
    printf("rate_hz %.0f\nsteps %ld\nmemory_locked %d\nerrors %ld\n", rate, n, locked, errors);
    printf("step_us_p50 %.2f\nstep_us_p99 %.2f\nstep_us_max %.2f\n", step_us[n / 2], step_us[(n * 99) / 100], step_us[n - 1]);
    printf("wakeup_late_us_p50 %.2f\nwakeup_late_us_p99 %.2f\nwakeup_late_us_max %.2f\n", late_us[n / 2], late_us[(n * 99) / 100], late_us[n - 1]);
    printf("missed_deadlines %ld\nlimited_steps %ld\n", missed, limited_steps);
    printf("peak_surge_m %.4f\npeak_pitch_deg %.3f\n", peak_surge, peak_pitch * 180 / M_PI);
    free(step_us);
    free(late_us);
    dlclose(lib);
    return errors ? 1 : 0;
}
