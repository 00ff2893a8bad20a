/* A minimal FMI 2.0 co-simulation host for MotionCueing.so: the benchmark and the
 * allocation check of issue 8, both through the C API exactly as an importer calls it.
 *
 * Built by `cargo xtask bench` (and by tests/python/test_alloc.py) with the system compiler:
 *
 *     cc -O2 -std=gnu11 -rdynamic -o host tools/bench/host.c -ldl -lm
 *
 * Arguments are key=value pairs; every mode prints exactly one line of space-separated
 * key=value fields on stdout (a message, if any, is the last field: msg=... to the end).
 *
 *   mode=time   times fmi2SetReal (the inputs) + fmi2DoStep + fmi2GetReal (the outputs) per step,
 *               then each of the three calls alone
 *   mode=init   times fmi2ExitInitializationMode over fresh instances
 *   mode=alloc  counts heap allocations per phase (instantiate, initialise, set, step, get)
 *   mode=input  writes the moving input signal (steps x 8 doubles, native order) to file=
 *
 * Common keys: so= (the .so), guid=, uri= (fmuResourceLocation), in=vr,...x8 (inputs in the
 * order of INPUT_NAMES), out=vr,... (Real outputs read each step), alg=VR:VALUE
 * (fmi2SetInteger), fd=VR:VALUE (fmi2SetBoolean), cpu=N (pin to CPU N; -1: do not pin),
 * steps=, warmup=, batch=, reps=, logging=0|1 (alloc: fmi2SetDebugLogging on for all
 * categories, the positive control), raw=FILE (time: the per-batch ns per step, one a line),
 * parts=0 (time: skip timing each call alone), set=FILE (further parameters, set after alg= and
 * fd=: one a line, "r VR VALUE" fmi2SetReal, "i VR VALUE" fmi2SetInteger, "b VR VALUE"
 * fmi2SetBoolean; read once at start, before any allocation is counted).
 *
 * Allocation counting: this executable defines malloc, calloc, realloc, free and the aligned
 * allocators, forwarding to glibc's __libc_* entry points. An executable's definitions come
 * first in the dynamic symbol lookup, so the Rust allocator inside the dlopen'ed library
 * (std's System allocator calls malloc/calloc/realloc/posix_memalign) reaches these
 * wrappers. Counting is switched on only around the FMI call being measured, and off inside
 * the logger callback so that only the library's own allocations are counted.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <sched.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* ---- allocation counting -------------------------------------------------------------- */

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void __libc_free(void *);
extern void *__libc_memalign(size_t, size_t);

static volatile int counting;
static unsigned long n_alloc, n_free;

void *malloc(size_t n) {
    if (counting) n_alloc++;
    return __libc_malloc(n);
}
void *calloc(size_t k, size_t n) {
    if (counting) n_alloc++;
    return __libc_calloc(k, n);
}
void *realloc(void *p, size_t n) {
    if (counting) n_alloc++;
    return __libc_realloc(p, n);
}
void free(void *p) {
    if (counting && p) n_free++;
    __libc_free(p);
}
void *memalign(size_t a, size_t n) {
    if (counting) n_alloc++;
    return __libc_memalign(a, n);
}
void *aligned_alloc(size_t a, size_t n) {
    if (counting) n_alloc++;
    return __libc_memalign(a, n);
}
int posix_memalign(void **out, size_t a, size_t n) {
    if (counting) n_alloc++;
    void *p = __libc_memalign(a, n);
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}

/* ---- the FMI 2.0 entry points, looked up in the library by load() ---------------------- */

#include "../../include/fmi2.h"

static struct {
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2SetRealTYPE *SetReal;
    fmi2GetRealTYPE *GetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2DoStepTYPE *DoStep;
} fmi;

/* ---- logger: keeps the last warning or error for the report ---------------------------- */

static char last_msg[2048];
static int verbose;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    int was = counting;
    counting = 0;
    char buf[sizeof last_msg];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    if (status != 0) {
        memcpy(last_msg, buf, sizeof buf);
        for (char *p = last_msg; *p; p++)
            if (*p == '\n') *p = ' ';
    }
    if (verbose || status >= 3) fprintf(stderr, "[%s] %s %d: %s\n", name, category, status, buf);
    counting = was;
}

static void *cb_calloc(size_t k, size_t n) { return calloc(k, n); }
static void cb_free(void *p) { free(p); }

/* ---- arguments -------------------------------------------------------------------------- */

static int argc_;
static char **argv_;

static const char *arg(const char *key, const char *dflt) {
    size_t n = strlen(key);
    for (int i = 1; i < argc_; i++)
        if (strncmp(argv_[i], key, n) == 0 && argv_[i][n] == '=') return argv_[i] + n + 1;
    return dflt;
}

static long arg_long(const char *key, long dflt) {
    const char *s = arg(key, NULL);
    return s ? strtol(s, NULL, 10) : dflt;
}

static void die(const char *what) {
    printf("error=1 msg=%s\n", what);
    exit(1);
}

/* Parses "a,b,c" into vr[], returns the count. */
static size_t vr_list(const char *key, fmi2ValueReference *vr, size_t cap) {
    const char *s = arg(key, NULL);
    size_t n = 0;
    if (!s || !*s) return 0;
    while (*s && n < cap) {
        char *end;
        vr[n++] = (fmi2ValueReference)strtoul(s, &end, 10);
        if (end == s) die("bad value-reference list");
        s = (*end == ',') ? end + 1 : end;
    }
    return n;
}

/* Parses "VR:VALUE"; returns 0 if the key is absent. */
static int vr_value(const char *key, fmi2ValueReference *vr, int *value) {
    const char *s = arg(key, NULL);
    if (!s) return 0;
    if (sscanf(s, "%u:%d", vr, value) != 2) die("bad VR:VALUE");
    return 1;
}

/* ---- the moving input ------------------------------------------------------------------ */

/* The eight inputs, in the order of in=: vehicle.acceleration.{x,y,z} (m/s2, kinematic),
 * vehicle.angularVelocity.{x,y,z} (rad/s), vehicle.attitude.{roll,pitch} (rad). Each is a
 * sum of two sines whose frequencies are whole multiples of 1/PERIOD, so the table repeats
 * seamlessly; amplitudes are road-vehicle-like and keep the platform inside its envelope. */
#define N_IN 8
#define PERIOD_STEPS 8192 /* 8.192 s at 1 ms */
static const double AMP[N_IN][2] = {{0.6, 0.3}, {1.0, 0.4}, {0.5, 0.2}, {0.08, 0.03},
                                    {0.06, 0.02}, {0.15, 0.05}, {0.02, 0.01}, {0.012, 0.005}};
static const int CYC[N_IN][2] = {{2, 13}, {3, 17}, {5, 29}, {4, 11}, {3, 19}, {1, 7}, {1, 5}, {1, 3}};

static double *input_table(void) {
    double *u = malloc(sizeof(double) * N_IN * PERIOD_STEPS);
    if (!u) die("out of memory");
    for (int k = 0; k < PERIOD_STEPS; k++)
        for (int j = 0; j < N_IN; j++) {
            double ph = 2.0 * M_PI * (double)k / PERIOD_STEPS;
            u[k * N_IN + j] = AMP[j][0] * sin(CYC[j][0] * ph + 0.3 * j) +
                              AMP[j][1] * sin(CYC[j][1] * ph + 0.7 * j);
        }
    return u;
}

/* ---- instance life cycle ---------------------------------------------------------------- */

static fmi2CallbackFunctions callbacks = {logger, cb_calloc, cb_free, NULL, NULL};

static void load(void) {
    const char *so = arg("so", NULL);
    if (!so) die("so= missing");
    void *h = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!h) die(dlerror());
#define SYM(f)                                                      \
    do {                                                            \
        *(void **)&fmi.f = dlsym(h, "fmi2" #f);                     \
        if (!fmi.f) die("missing symbol fmi2" #f);                  \
    } while (0)
    SYM(Instantiate);
    SYM(FreeInstance);
    SYM(SetDebugLogging);
    SYM(SetupExperiment);
    SYM(EnterInitializationMode);
    SYM(ExitInitializationMode);
    SYM(Terminate);
    SYM(SetReal);
    SYM(GetReal);
    SYM(SetInteger);
    SYM(SetBoolean);
    SYM(DoStep);
#undef SYM
}

static fmi2Component instantiate(int logging) {
    fmi2Component c = fmi.Instantiate("bench", fmi2CoSimulation, arg("guid", ""),
                                      arg("uri", NULL), &callbacks, 0, logging);
    if (!c) die("fmi2Instantiate returned NULL");
    return c;
}

/* The parameters of set=FILE (read_settings). */
#define MAX_SET 256
static struct {
    char kind;
    fmi2ValueReference vr;
    double value;
} settings[MAX_SET];
static size_t n_settings;

static void read_settings(void) {
    const char *file = arg("set", NULL);
    if (!file) return;
    FILE *fp = fopen(file, "r");
    if (!fp) die("cannot read set=");
    char kind;
    unsigned vr;
    double value;
    while (fscanf(fp, " %c %u %lf", &kind, &vr, &value) == 3) {
        if (n_settings == MAX_SET) die("set=: too many parameters");
        if (kind != 'r' && kind != 'i' && kind != 'b') die("set=: a line is not r, i or b");
        settings[n_settings].kind = kind;
        settings[n_settings].vr = vr;
        settings[n_settings].value = value;
        n_settings++;
    }
    if (!feof(fp)) die("set=: a line is not KIND VR VALUE");
    fclose(fp);
}

/* Setup, EnterInitializationMode and the parameters alg=, fd= and set=. Returns the worst
 * status. */
static fmi2Status configure(fmi2Component c) {
    fmi2Status s = fmi.SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
    if (s > 1) return s;
    s = fmi.EnterInitializationMode(c);
    if (s > 1) return s;
    fmi2ValueReference vr;
    int v;
    if (vr_value("alg", &vr, &v) && (s = fmi.SetInteger(c, &vr, 1, &v)) > 1) return s;
    if (vr_value("fd", &vr, &v) && (s = fmi.SetBoolean(c, &vr, 1, &v)) > 1) return s;
    for (size_t i = 0; i < n_settings; i++) {
        fmi2ValueReference r = settings[i].vr;
        double x = settings[i].value;
        int k = (int)x;
        s = settings[i].kind == 'r'   ? fmi.SetReal(c, &r, 1, &x)
            : settings[i].kind == 'i' ? fmi.SetInteger(c, &r, 1, &k)
                                      : fmi.SetBoolean(c, &r, 1, &k);
        if (s > 1) return s;
    }
    return 0;
}

static double now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

/* CPU time of this thread: it does not advance while the thread is preempted. */
static double cpu_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The q-quantile of sorted x[0..n) (nearest rank). */
static double quantile(const double *x, size_t n, double q) {
    size_t i = (size_t)floor(q * (double)(n - 1) + 0.5);
    return x[i < n ? i : n - 1];
}

static int pin(void) {
    long cpu = arg_long("cpu", -1);
    if (cpu < 0) return -1;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET((int)cpu, &set);
    return sched_setaffinity(0, sizeof set, &set) == 0 ? (int)cpu : -1;
}

/* ---- modes ------------------------------------------------------------------------------ */

#define MAX_OUT 64
#define H 1e-3
/* The worst status so far (statuses are ordered: OK < Warning < Discard < Error < Fatal). */
#define WORST(call)                   \
    do {                              \
        fmi2Status s_ = (call);       \
        if (s_ > worst) worst = s_;   \
    } while (0)

static int mode_time(void) {
    fmi2ValueReference in[N_IN], out[MAX_OUT];
    if (vr_list("in", in, N_IN) != N_IN) die("in= needs 8 value references");
    size_t n_out = vr_list("out", out, MAX_OUT);
    /* fdout=: outputs of the FD301 port; read each step too when given, and checked for an effect */
    fmi2ValueReference fdout[8];
    size_t n_fd = vr_list("fdout", fdout, 8);
    for (size_t i = 0; i < n_fd && n_out < MAX_OUT; i++) out[n_out++] = fdout[i];
    long warmup = arg_long("warmup", 10000), steps = arg_long("steps", 200000);
    long batch = arg_long("batch", 100);
    if (steps < batch || batch < 1) die("steps must be >= batch >= 1");
    int cpu = pin();
    double *u = input_table();
    long n_batch = steps / batch;
    double *per_batch = malloc(sizeof(double) * (size_t)n_batch);
    double *single = malloc(sizeof(double) * (size_t)steps);
    double *single_cpu = malloc(sizeof(double) * (size_t)steps);
    if (!per_batch || !single || !single_cpu) die("out of memory");
    double y[MAX_OUT] = {0};

    fmi2Component c = instantiate(0);
    fmi2Status s = configure(c);
    if (s <= 1) s = fmi.ExitInitializationMode(c);
    if (s > 1) {
        printf("available=0 status=%d msg=%s\n", s, last_msg);
        fmi.FreeInstance(c);
        return 0;
    }
    double t = 0.0, fd_abs = 0.0;
    long k = 0;
    fmi2Status worst = 0;
#define STEP()                                                                      \
    do {                                                                            \
        WORST(fmi.SetReal(c, in, N_IN, u + (k % PERIOD_STEPS) * N_IN));             \
        WORST(fmi.DoStep(c, t, H, 1));                                              \
        WORST(fmi.GetReal(c, out, n_out, y));                                       \
        t += H;                                                                     \
        k++;                                                                        \
    } while (0)
    for (long i = 0; i < warmup; i++) STEP();
    /* Pass 1: batches of `batch` steps, one clock read per batch (median and spread). */
    for (long b = 0; b < n_batch; b++) {
        double t0 = now_ns();
        for (long i = 0; i < batch; i++) STEP();
        per_batch[b] = (now_ns() - t0) / (double)batch;
        for (size_t i = n_out - n_fd; i < n_out; i++) fd_abs += fabs(y[i]);
    }
    /* Pass 2: every step timed alone (the tail a real-time loop sees; includes one clock read). */
    for (long i = 0; i < steps; i++) {
        double t0 = now_ns();
        STEP();
        single[i] = now_ns() - t0;
    }
    /* Pass 2b: every step timed alone in thread CPU time, which stops while the thread is
     * preempted: the worst step of the code itself on a shared machine (includes one
     * clock_gettime(CLOCK_THREAD_CPUTIME_ID), a system call). */
    for (long i = 0; i < steps; i++) {
        double t0 = cpu_ns();
        STEP();
        single_cpu[i] = cpu_ns() - t0;
    }
    double final_y[MAX_OUT];
    memcpy(final_y, y, sizeof y);
    /* Pass 3: each call alone, batches of `batch` calls (where the time of a step goes). The
     * inputs are set without stepping, then stepped while held: same code paths, other data. */
    double part[3] = {NAN, NAN, NAN};
    double *tmp = malloc(sizeof(double) * (size_t)n_batch);
    if (!tmp) die("out of memory");
    for (int which = 0; which < 3 * (arg_long("parts", 1) != 0); which++) {
        for (long b = 0; b < n_batch; b++) {
            double t0 = now_ns();
            for (long i = 0; i < batch; i++, k++) {
                if (which == 0) WORST(fmi.SetReal(c, in, N_IN, u + (k % PERIOD_STEPS) * N_IN));
                if (which == 1) {
                    WORST(fmi.DoStep(c, t, H, 1));
                    t += H;
                }
                if (which == 2) WORST(fmi.GetReal(c, out, n_out, y));
            }
            tmp[b] = (now_ns() - t0) / (double)batch;
        }
        qsort(tmp, (size_t)n_batch, sizeof(double), cmp_double);
        part[which] = quantile(tmp, n_batch, 0.5);
    }
    free(tmp);
    /* The cost of one clock read, to judge pass 2. */
    double t0 = now_ns();
    for (int i = 0; i < 100000; i++) (void)now_ns();
    double clock_ns = (now_ns() - t0) / 100000.0;

    fmi.Terminate(c);
    fmi.FreeInstance(c);
    const char *raw = arg("raw", NULL);
    if (raw) {
        FILE *fp = fopen(raw, "w");
        if (!fp) die("cannot write raw=");
        for (long b = 0; b < n_batch; b++) fprintf(fp, "%.3f\n", per_batch[b]);
        fclose(fp);
    }
    qsort(per_batch, (size_t)n_batch, sizeof(double), cmp_double);
    qsort(single, (size_t)steps, sizeof(double), cmp_double);
    qsort(single_cpu, (size_t)steps, sizeof(double), cmp_double);
    printf("available=1 cpu=%d steps=%ld batch=%ld warmup=%ld status=%d outputs=%zu", cpu, steps,
           batch, warmup, worst, n_out);
    printf(" median_ns=%.2f p10_ns=%.2f p90_ns=%.2f min_ns=%.2f max_batch_ns=%.2f",
           quantile(per_batch, n_batch, 0.5), quantile(per_batch, n_batch, 0.1),
           quantile(per_batch, n_batch, 0.9), per_batch[0], per_batch[n_batch - 1]);
    printf(" single_p50_ns=%.0f single_p99_ns=%.0f single_p999_ns=%.0f single_p9999_ns=%.0f"
           " single_max_ns=%.0f clock_ns=%.1f",
           quantile(single, steps, 0.5), quantile(single, steps, 0.99),
           quantile(single, steps, 0.999), quantile(single, steps, 0.9999), single[steps - 1],
           clock_ns);
    printf(" cpu_p99_ns=%.0f cpu_p9999_ns=%.0f cpu_max_ns=%.0f", quantile(single_cpu, steps, 0.99),
           quantile(single_cpu, steps, 0.9999), single_cpu[steps - 1]);
    printf(" setreal_ns=%.2f dostep_ns=%.2f getreal_ns=%.2f", part[0], part[1], part[2]);
    printf(" fd_abs_sum=%.17g final=", fd_abs);
    for (size_t i = 0; i < n_out; i++) printf("%s%.17g", i ? "," : "", final_y[i]);
    printf(" time_s=%.3f\n", t);
    free(u);
    free(per_batch);
    free(single);
    free(single_cpu);
    return 0;
}

static int mode_init(void) {
    long reps = arg_long("reps", 21);
    int cpu = pin();
    double *ms = malloc(sizeof(double) * (size_t)reps);
    if (!ms) die("out of memory");
    for (long r = 0; r < reps; r++) {
        fmi2Component c = instantiate(0);
        fmi2Status s = configure(c);
        double t0 = now_ns();
        if (s <= 1) s = fmi.ExitInitializationMode(c);
        ms[r] = (now_ns() - t0) * 1e-6;
        fmi.FreeInstance(c);
        if (s > 1) {
            printf("available=0 status=%d msg=%s\n", s, last_msg);
            return 0;
        }
    }
    qsort(ms, (size_t)reps, sizeof(double), cmp_double);
    printf("available=1 cpu=%d reps=%ld median_ms=%.4f min_ms=%.4f max_ms=%.4f\n", cpu, reps,
           quantile(ms, reps, 0.5), ms[0], ms[reps - 1]);
    free(ms);
    return 0;
}

/* Counts allocations phase by phase; the step phases over `steps` steps after initialisation. */
static int mode_alloc(void) {
    fmi2ValueReference in[N_IN], out[MAX_OUT];
    if (vr_list("in", in, N_IN) != N_IN) die("in= needs 8 value references");
    size_t n_out = vr_list("out", out, MAX_OUT);
    long steps = arg_long("steps", 2000);
    int logging = (int)arg_long("logging", 0);
    double *u = input_table();
    double y[MAX_OUT];
    unsigned long a[6] = {0}, f[6] = {0};
    enum { INST, INIT, SET, STEP, GET, END };
#define COUNTED(phase, call)                          \
    do {                                              \
        unsigned long a0 = n_alloc, f0 = n_free;      \
        counting = 1;                                 \
        call;                                         \
        counting = 0;                                 \
        a[phase] += n_alloc - a0;                     \
        f[phase] += n_free - f0;                      \
    } while (0)
    fmi2Component c = NULL;
    COUNTED(INST, c = instantiate(logging));
    fmi2Status s = 0;
    if (logging) {
        /* all categories, logFmiCalls included: every call formats a message */
        COUNTED(INIT, s = fmi.SetDebugLogging(c, 1, 0, NULL));
    }
    COUNTED(INIT, s = s > 1 ? s : configure(c));
    COUNTED(INIT, s = s > 1 ? s : fmi.ExitInitializationMode(c));
    if (s > 1) {
        printf("available=0 status=%d msg=%s\n", s, last_msg);
        fmi.FreeInstance(c);
        return 0;
    }
    double t = 0.0;
    fmi2Status worst = 0;
    for (long k = 0; k < steps; k++) {
        COUNTED(SET, WORST(fmi.SetReal(c, in, N_IN, u + (k % PERIOD_STEPS) * N_IN)));
        COUNTED(STEP, WORST(fmi.DoStep(c, t, H, 1)));
        COUNTED(GET, WORST(fmi.GetReal(c, out, n_out, y)));
        t += H;
    }
    COUNTED(END, fmi.Terminate(c); fmi.FreeInstance(c));
    printf("available=1 steps=%ld logging=%d status=%d", steps, logging, worst);
    printf(" instantiate=%lu init=%lu setreal=%lu dostep=%lu getreal=%lu end=%lu", a[INST],
           a[INIT], a[SET], a[STEP], a[GET], a[END]);
    printf(" frees_step=%lu frees_end=%lu\n", f[SET] + f[STEP] + f[GET], f[END]);
    free(u);
    return 0;
}

static int mode_input(void) {
    const char *file = arg("file", NULL);
    if (!file) die("file= missing");
    double *u = input_table();
    FILE *fp = fopen(file, "wb");
    if (!fp || fwrite(u, sizeof(double) * N_IN, PERIOD_STEPS, fp) != PERIOD_STEPS) die("cannot write file=");
    fclose(fp);
    printf("period_steps=%d inputs=%d file=%s\n", PERIOD_STEPS, N_IN, file);
    free(u);
    return 0;
}

int main(int argc, char **argv) {
    argc_ = argc;
    argv_ = argv;
    verbose = (int)arg_long("verbose", 0);
    const char *mode = arg("mode", "time");
    if (strcmp(mode, "input") == 0) return mode_input();
    read_settings();
    load();
    if (strcmp(mode, "time") == 0) return mode_time();
    if (strcmp(mode, "init") == 0) return mode_init();
    if (strcmp(mode, "alloc") == 0) return mode_alloc();
    die("unknown mode");
    return 1;
}
