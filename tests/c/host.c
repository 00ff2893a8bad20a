/*
 * A small FMI 2.0 co-simulation master in plain C, for the robustness tests
 * (tests/python/test_robustness.py builds it with the system cc and runs it) and for the
 * platform tests (tests/python/test_platforms.py builds it with each cross gcc and runs it
 * natively, under qemu-aarch64 and under wine).
 *
 *   host LIB GUID INPUTS OUTPUTS ALGORITHM_VR COMMAND [ARGS]
 *
 * LIB is the library of the unpacked FMU (binaries/<platform>/MotionCueing.*), GUID its GUID, INPUTS and
 * OUTPUTS comma-separated Real value references, ALGORITHM_VR the Integer value reference
 * of `algorithm`. Commands (each prints `key value` lines on stdout, exits 0 on success):
 *
 *   steps N H     one instance, N steps of H; the largest |FMU time - master time| and the
 *                 resident memory, open files and mappings at 10 % and at the end.
 *   cycles N      N instantiate/initialise/step/state/free cycles; memory, files, mappings
 *                 after the first 10 % and at the end.
 *   threads       eight instances in eight threads against the same eight runs in series
 *                 (bit for bit), and one instance instantiated, stepped and freed on three
 *                 different threads.
 *   tour          every function once or more, states and errors included (for valgrind).
 *   hash N ALG    one instance of algorithm ALG, N steps of 1 ms with inputs made of + - * /
 *                 only (the same bits on every platform): `hash` of every output after every
 *                 step (FNV-1a 64 of the IEEE bytes) and the `last` outputs.
 *   save N ALG F  N such steps, the FMU state serialised into file F, then N more steps:
 *                 `hash` of those N.
 *   resume N ALG F  a new instance, the state of file F deserialised and set, then steps
 *                 N .. 2N-1: `hash` of those N (equal to save's when F restores exactly).
 *
 * steps, cycles and threads read /proc and use pthreads: Linux only. tour, hash, save and
 * resume are portable C (LoadLibrary on Windows). Build with -ffp-contract=off, so that no
 * compiler fuses the input arithmetic into FMAs on one platform and not on another.
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <windows.h>
#else
#include <dirent.h>
#include <dlfcn.h>
#include <malloc.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "../../include/fmi2.h"

/* The FMI 2.0 functions of the library, each looked up by name in load(). */
typedef struct {
    void *lib;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2GetVersionTYPE *GetVersion;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2GetStringTYPE *GetString;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2SetStringTYPE *SetString;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2GetDirectionalDerivativeTYPE *GetDirectionalDerivative;
    fmi2SetRealInputDerivativesTYPE *SetRealInputDerivatives;
    fmi2GetRealOutputDerivativesTYPE *GetRealOutputDerivatives;
    fmi2DoStepTYPE *DoStep;
    fmi2CancelStepTYPE *CancelStep;
    fmi2GetStatusTYPE *GetStatus;
    fmi2GetRealStatusTYPE *GetRealStatus;
    fmi2GetIntegerStatusTYPE *GetIntegerStatus;
    fmi2GetBooleanStatusTYPE *GetBooleanStatus;
    fmi2GetStringStatusTYPE *GetStringStatus;
} Api;

static const char *FMU_GUID;
static fmi2ValueReference IN_VR[16], OUT_VR[256], ALG_VR;
static size_t N_IN, N_OUT;

static void die(const char *what) {
    fprintf(stderr, "host: %s\n", what);
    exit(1);
}

#define CHECK(call, want)                                                                    \
    do {                                                                                     \
        fmi2Status s_ = (call);                                                              \
        if (s_ != (want)) {                                                                  \
            fprintf(stderr, "host: %s:%d: %s returned %d, expected %d\n", __FILE__, __LINE__, \
                    #call, s_, (want));                                                      \
            exit(1);                                                                         \
        }                                                                                    \
    } while (0)

#ifdef _WIN32
static void *dlopen_(const char *path) { return (void *)LoadLibraryA(path); }
static void *dlsym_(void *lib, const char *name) {
    FARPROC f = GetProcAddress((HMODULE)lib, name);
    void *p; /* a function pointer as the object pointer dlsym returns, without a cast ISO C forbids */
    memcpy(&p, &f, sizeof p);
    return p;
}
static const char *dlerror_(void) {
    static char buf[64];
    snprintf(buf, sizeof buf, "LoadLibrary failed (error %lu)", (unsigned long)GetLastError());
    return buf;
}
#else
static void *dlopen_(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *dlsym_(void *lib, const char *name) { return dlsym(lib, name); }
static const char *dlerror_(void) { return dlerror(); }
#endif

static void *sym(void *lib, const char *name) {
    void *p = dlsym_(lib, name);
    if (!p) {
        fprintf(stderr, "host: %s is not exported\n", name);
        exit(1);
    }
    return p;
}

static Api load(const char *path) {
    Api a;
    a.lib = dlopen_(path);
    if (!a.lib) die(dlerror_());
#define S(f) *(void **)(&a.f) = sym(a.lib, "fmi2" #f)
    S(GetTypesPlatform); S(GetVersion); S(SetDebugLogging); S(Instantiate); S(FreeInstance);
    S(SetupExperiment); S(EnterInitializationMode); S(ExitInitializationMode); S(Terminate);
    S(Reset); S(GetReal); S(GetInteger); S(GetBoolean); S(GetString); S(SetReal); S(SetInteger);
    S(SetBoolean); S(SetString); S(GetFMUstate); S(SetFMUstate); S(FreeFMUstate);
    S(SerializedFMUstateSize); S(SerializeFMUstate); S(DeSerializeFMUstate);
    S(GetDirectionalDerivative); S(SetRealInputDerivatives); S(GetRealOutputDerivatives);
    S(DoStep); S(CancelStep); S(GetStatus); S(GetRealStatus); S(GetIntegerStatus);
    S(GetBooleanStatus); S(GetStringStatus);
#undef S
    return a;
}

/* Per-instance logging: a count, and the text when MOTION_CUEING_HOST_VERBOSE is set. */
typedef struct {
    long messages;
    int verbose;
} Log;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    char buf[2048];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    Log *l = env;
    if (l) {
        l->messages++;
        if (l->verbose) fprintf(stderr, "[%s %d %s] %s\n", name, status, category, buf);
    }
}

static fmi2CallbackFunctions callbacks(Log *l) {
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, l};
    l->messages = 0;
    l->verbose = getenv("MOTION_CUEING_HOST_VERBOSE") != NULL;
    return cb;
}

static fmi2Component ready(const Api *a, const char *name, Log *log, int algorithm) {
    fmi2CallbackFunctions cb = callbacks(log);
    fmi2Component c =
        a->Instantiate(name, fmi2CoSimulation, FMU_GUID, "file:///nonexistent/resources", &cb, 0, 0);
    if (!c) die("fmi2Instantiate returned NULL");
    CHECK(a->SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    CHECK(a->EnterInitializationMode(c), fmi2OK);
    fmi2Integer alg = algorithm;
    CHECK(a->SetInteger(c, &ALG_VR, 1, &alg), fmi2OK);
    CHECK(a->ExitInitializationMode(c), fmi2OK);
    return c;
}

/* Deterministic, lively inputs for step k of run `seed`. */
static void inputs(size_t k, int seed, fmi2Real *u) {
    double t = 1e-3 * (double)k;
    for (size_t i = 0; i < N_IN; i++) {
        double amp = i < 3 ? 3.0 : (i < 6 ? 0.3 : 0.05);
        u[i] = amp * sin((0.3 + 0.17 * (double)i + 0.05 * seed) * t + (double)i);
    }
}

static uint64_t fnv(uint64_t h, const void *p, size_t n) {
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        h ^= b[i];
        h *= 0x100000001b3ULL;
    }
    return h;
}

/* Steps k0 .. k0+n of `c` from its time, hashing every output after every step. */
static uint64_t run(const Api *a, fmi2Component c, size_t k0, size_t n, int seed, uint64_t h) {
    fmi2Real u[16], y[256], t;
    for (size_t k = k0; k < k0 + n; k++) {
        inputs(k, seed, u);
        CHECK(a->SetReal(c, IN_VR, N_IN, u), fmi2OK);
        CHECK(a->GetRealStatus(c, fmi2LastSuccessfulTime, &t), fmi2OK);
        CHECK(a->DoStep(c, t, 1e-3, 1), fmi2OK);
        CHECK(a->GetReal(c, OUT_VR, N_OUT, y), fmi2OK);
        h = fnv(h, y, N_OUT * sizeof y[0]);
    }
    return h;
}

/* Inputs of step k from + - * / only, so every platform computes the same bits: each input a
 * smooth periodic bump (a cubic of the phase), with its own period and amplitude. */
static void exact_inputs(size_t k, fmi2Real *u) {
    for (size_t i = 0; i < N_IN; i++) {
        size_t period = 700 + 130 * i;                   /* steps */
        double x = (double)((k + 97 * i) % period) / (double)period; /* phase in [0, 1) */
        double bump = 16.0 * x * x * (1.0 - x) * (1.0 - x) - 0.5;   /* in [-0.5, 0.5] */
        double amp = i < 3 ? 6.0 : (i < 6 ? 0.6 : 0.1);
        u[i] = amp * bump;
    }
}

/* Steps k0 .. k0+n of `c` with the exact inputs; the hash of every output after every step. */
static uint64_t run_exact(const Api *a, fmi2Component c, size_t k0, size_t n, fmi2Real *y) {
    fmi2Real u[16];
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t k = k0; k < k0 + n; k++) {
        exact_inputs(k, u);
        CHECK(a->SetReal(c, IN_VR, N_IN, u), fmi2OK);
        CHECK(a->DoStep(c, 1e-3 * (double)k, 1e-3, 1), fmi2OK);
        CHECK(a->GetReal(c, OUT_VR, N_OUT, y), fmi2OK);
        h = fnv(h, y, N_OUT * sizeof y[0]);
    }
    return h;
}

static void print_outputs(uint64_t h, const fmi2Real *y) {
    printf("hash %016llx\nlast", (unsigned long long)h);
    for (size_t i = 0; i < N_OUT; i++) printf(" %.17g", y[i]);
    printf("\n");
}

static int cmd_hash(const Api *a, long n, int alg) {
    Log log;
    fmi2Real y[256];
    fmi2Component c = ready(a, "hash", &log, alg);
    print_outputs(run_exact(a, c, 0, (size_t)n, y), y);
    CHECK(a->Terminate(c), fmi2OK);
    a->FreeInstance(c);
    return 0;
}

static int cmd_save(const Api *a, long n, int alg, const char *file) {
    Log log;
    fmi2Real y[256];
    fmi2Component c = ready(a, "save", &log, alg);
    run_exact(a, c, 0, (size_t)n, y);
    fmi2FMUstate s = NULL;
    CHECK(a->GetFMUstate(c, &s), fmi2OK);
    size_t size = 0;
    CHECK(a->SerializedFMUstateSize(c, s, &size), fmi2OK);
    fmi2Byte *buf = malloc(size);
    if (!buf) die("malloc");
    CHECK(a->SerializeFMUstate(c, s, buf, size), fmi2OK);
    FILE *f = fopen(file, "wb");
    if (!f || fwrite(buf, 1, size, f) != size || fclose(f) != 0) die("cannot write the state file");
    free(buf);
    CHECK(a->FreeFMUstate(c, &s), fmi2OK);
    printf("state_bytes %zu\n", size);
    print_outputs(run_exact(a, c, (size_t)n, (size_t)n, y), y);
    CHECK(a->Terminate(c), fmi2OK);
    a->FreeInstance(c);
    return 0;
}

static int cmd_resume(const Api *a, long n, int alg, const char *file) {
    Log log;
    fmi2Real y[256];
    FILE *f = fopen(file, "rb");
    if (!f) die("cannot open the state file");
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    if (size <= 0) die("empty state file");
    fmi2Byte *buf = malloc((size_t)size);
    if (!buf || fread(buf, 1, (size_t)size, f) != (size_t)size) die("cannot read the state file");
    fclose(f);
    fmi2Component c = ready(a, "resume", &log, alg);
    fmi2FMUstate s = NULL;
    CHECK(a->DeSerializeFMUstate(c, buf, (size_t)size, &s), fmi2OK);
    free(buf);
    CHECK(a->SetFMUstate(c, s), fmi2OK);
    CHECK(a->FreeFMUstate(c, &s), fmi2OK);
    print_outputs(run_exact(a, c, (size_t)n, (size_t)n, y), y);
    CHECK(a->Terminate(c), fmi2OK);
    a->FreeInstance(c);
    return 0;
}

#ifndef _WIN32
/* Resident memory (kB), open file descriptors, memory mappings of this process. */
static void usage(long *rss_kb, long *fds, long *maps) {
    long pages = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f || fscanf(f, "%ld %ld", &pages, &resident) != 2) die("/proc/self/statm");
    fclose(f);
    *rss_kb = resident * (sysconf(_SC_PAGESIZE) / 1024);
    *fds = 0;
    DIR *d = opendir("/proc/self/fd");
    if (!d) die("/proc/self/fd");
    while (readdir(d)) (*fds)++;
    closedir(d);
    *maps = 0;
    f = fopen("/proc/self/maps", "r");
    if (!f) die("/proc/self/maps");
    for (int ch; (ch = fgetc(f)) != EOF;)
        if (ch == '\n') (*maps)++;
    fclose(f);
}

static void print_usage(const char *when) {
    long rss, fds, maps;
    usage(&rss, &fds, &maps);
    struct mallinfo2 m = mallinfo2(); /* bytes in use on the malloc heap, exact */
    printf("%s_rss_kb %ld\n%s_fds %ld\n%s_maps %ld\n%s_heap_bytes %zu\n", when, rss, when, fds, when, maps,
           when, m.uordblks + m.hblkhd);
}

static int cmd_steps(const Api *a, long n, double h) {
    Log log;
    fmi2Component c = ready(a, "steps", &log, 4);
    fmi2Real u[16], t_fmu, t = 0.0, worst = 0.0;
    for (long k = 0; k < n; k++) {
        inputs((size_t)k, 0, u);
        CHECK(a->SetReal(c, IN_VR, N_IN, u), fmi2OK);
        CHECK(a->DoStep(c, t, h, 1), fmi2OK);
        t += h; /* the master's own clock, with its rounding */
        CHECK(a->GetRealStatus(c, fmi2LastSuccessfulTime, &t_fmu), fmi2OK);
        if (fabs(t_fmu - t) > worst) worst = fabs(t_fmu - t);
        if (k + 1 == n / 10) print_usage("early");
        if (k + 1 == n / 2) print_usage("middle");
    }
    print_usage("late");
    printf("steps %ld\nmaster_time %.17g\nfmu_time %.17g\nmax_time_difference %.3g\n", n, t, t_fmu, worst);
    printf("log_messages %ld\n", log.messages);
    CHECK(a->Terminate(c), fmi2OK);
    a->FreeInstance(c);
    return 0;
}

static int cmd_cycles(const Api *a, long n) {
    for (long i = 0; i < n; i++) {
        Log log;
        /* classical, adaptive, cnsBased in turn; optimal (1.5 ms of Riccati design) every 50th */
        static const int algorithms[3] = {1, 2, 4};
        fmi2Component c = ready(a, "cycle", &log, i % 50 == 7 ? 3 : algorithms[i % 3]);
        run(a, c, 0, 5, 0, 0);
        fmi2FMUstate s = NULL, kept = NULL;
        CHECK(a->GetFMUstate(c, &s), fmi2OK);
        CHECK(a->GetFMUstate(c, &kept), fmi2OK); /* left for FreeInstance to free */
        size_t size = 0;
        CHECK(a->SerializedFMUstateSize(c, s, &size), fmi2OK);
        fmi2Byte *buf = malloc(size);
        CHECK(a->SerializeFMUstate(c, s, buf, size), fmi2OK);
        fmi2FMUstate d = NULL;
        CHECK(a->DeSerializeFMUstate(c, buf, size, &d), fmi2OK);
        free(buf);
        CHECK(a->SetFMUstate(c, d), fmi2OK);
        CHECK(a->FreeFMUstate(c, &s), fmi2OK);
        CHECK(a->FreeFMUstate(c, &d), fmi2OK);
        CHECK(a->Terminate(c), fmi2OK);
        a->FreeInstance(c);
        if (i + 1 == n / 10) print_usage("early");
        if (i + 1 == n / 2) print_usage("middle");
    }
    print_usage("late");
    printf("cycles %ld\n", n);
    return 0;
}

typedef struct {
    const Api *a;
    int id;
    size_t steps;
    uint64_t hash;
    fmi2Component c;
    Log log;
    long tid;
} Job;

static void *job_whole_run(void *p) {
    Job *j = p;
    char name[32];
    snprintf(name, sizeof name, "thread%d", j->id);
    fmi2Component c = ready(j->a, name, &j->log, 1 + j->id % 4);
    j->hash = run(j->a, c, 0, j->steps, j->id, 0xcbf29ce484222325ULL);
    CHECK(j->a->Terminate(c), fmi2OK);
    j->a->FreeInstance(c);
    return NULL;
}

static void *job_instantiate(void *p) {
    Job *j = p;
    j->tid = (long)syscall(SYS_gettid);
    j->c = ready(j->a, "handoff", &j->log, 4);
    return NULL;
}

static void *job_step(void *p) {
    Job *j = p;
    j->tid = (long)syscall(SYS_gettid);
    j->hash = run(j->a, j->c, 0, j->steps, 7, 0xcbf29ce484222325ULL);
    return NULL;
}

static void *job_free(void *p) {
    Job *j = p;
    j->tid = (long)syscall(SYS_gettid);
    CHECK(j->a->Terminate(j->c), fmi2OK);
    j->a->FreeInstance(j->c);
    return NULL;
}

static void on_thread(void *(*f)(void *), Job *j) {
    pthread_t t;
    if (pthread_create(&t, NULL, f, j) != 0) die("pthread_create");
    pthread_join(t, NULL);
}

static int cmd_threads(const Api *a) {
    enum { N = 8, STEPS = 3000 };
    Job serial[N], parallel[N];
    pthread_t t[N];
    for (int i = 0; i < N; i++) {
        serial[i] = (Job){.a = a, .id = i, .steps = STEPS};
        job_whole_run(&serial[i]);
    }
    for (int i = 0; i < N; i++) {
        parallel[i] = (Job){.a = a, .id = i, .steps = STEPS};
        if (pthread_create(&t[i], NULL, job_whole_run, &parallel[i]) != 0) die("pthread_create");
    }
    for (int i = 0; i < N; i++) pthread_join(t[i], NULL);
    int same = 0;
    for (int i = 0; i < N; i++) {
        same += serial[i].hash == parallel[i].hash;
        printf("run%d %016llx %016llx\n", i, (unsigned long long)serial[i].hash,
               (unsigned long long)parallel[i].hash);
    }
    printf("parallel_equal_serial %d/%d\n", same, N);
    /* The runs differ from each other (different algorithms and inputs). */
    int distinct = 1;
    for (int i = 1; i < N; i++) distinct &= serial[i].hash != serial[0].hash;
    printf("runs_distinct %d\n", distinct);

    Job j = {.a = a, .id = 7, .steps = STEPS};
    Job alone = {.a = a, .id = 7, .steps = STEPS};
    on_thread(job_instantiate, &j);
    long ta = j.tid;
    on_thread(job_step, &j);
    long tb = j.tid;
    on_thread(job_free, &j);
    long tc = j.tid;
    /* the same run on the main thread */
    alone.c = ready(a, "handoff", &alone.log, 4);
    job_step(&alone);
    job_free(&alone);
    printf("handoff_threads %ld %ld %ld\n", ta, tb, tc);
    printf("handoff_equal %d\n", j.hash == alone.hash);
    return 0;
}

#endif /* !_WIN32 */

/* Every function, states and errors included; meant for valgrind memcheck. */
static int cmd_tour(const Api *a) {
    Log log;
    fmi2CallbackFunctions cb = callbacks(&log);
    if (strcmp(a->GetTypesPlatform(), "default") || strcmp(a->GetVersion(), "2.0")) die("inquiry");
    /* refused instantiations */
    if (a->Instantiate(NULL, fmi2CoSimulation, FMU_GUID, NULL, &cb, 0, 0)) die("NULL name accepted");
    if (a->Instantiate("x", fmi2CoSimulation, "{wrong}", NULL, &cb, 0, 0)) die("wrong FMU_GUID accepted");
    if (a->Instantiate("x", fmi2ModelExchange, FMU_GUID, NULL, &cb, 0, 0)) die("ModelExchange accepted");
    if (a->Instantiate("x", fmi2CoSimulation, FMU_GUID, NULL, NULL, 0, 0)) die("NULL callbacks accepted");
    fmi2Component c =
        a->Instantiate("tour", fmi2CoSimulation, FMU_GUID, "file:///tmp/a%20b/resources", &cb, 1, 1);
    if (!c) die("fmi2Instantiate");
    CHECK(a->SetDebugLogging(c, 1, 0, NULL), fmi2OK);
    const fmi2String cats[] = {"logEvents", "logFmiCalls"};
    CHECK(a->SetDebugLogging(c, 1, 2, cats), fmi2OK);
    CHECK(a->SetupExperiment(c, 1, 1e-6, 0.0, 1, 10.0), fmi2OK);
    CHECK(a->EnterInitializationMode(c), fmi2OK);
    fmi2Integer alg = 3; /* optimal: the Riccati designs allocate most */
    CHECK(a->SetInteger(c, &ALG_VR, 1, &alg), fmi2OK);
    CHECK(a->ExitInitializationMode(c), fmi2OK);
    uint64_t h = run(a, c, 0, 100, 1, 0);
    fmi2FMUstate s = NULL, d = NULL, leftover = NULL;
    CHECK(a->GetFMUstate(c, &s), fmi2OK);
    CHECK(a->GetFMUstate(c, &s), fmi2OK); /* reuse */
    CHECK(a->GetFMUstate(c, &leftover), fmi2OK);
    size_t size = 0;
    CHECK(a->SerializedFMUstateSize(c, s, &size), fmi2OK);
    fmi2Byte *buf = malloc(size);
    CHECK(a->SerializeFMUstate(c, s, buf, size), fmi2OK);
    uint64_t h1 = run(a, c, 100, 100, 1, 0);
    CHECK(a->DeSerializeFMUstate(c, buf, size, &d), fmi2OK);
    CHECK(a->SetFMUstate(c, d), fmi2OK);
    if (run(a, c, 100, 100, 1, 0) != h1) die("restored state differs");
    buf[size / 2] ^= 0x40;
    fmi2FMUstate bad = NULL;
    CHECK(a->DeSerializeFMUstate(c, buf, size, &bad), fmi2Error);
    CHECK(a->DeSerializeFMUstate(c, buf, 0, &bad), fmi2Error);
    free(buf);
    CHECK(a->SetFMUstate(c, s), fmi2OK); /* recovery from the error */
    CHECK(a->FreeFMUstate(c, &s), fmi2OK);
    CHECK(a->FreeFMUstate(c, &d), fmi2OK);
    CHECK(a->FreeFMUstate(c, &d), fmi2OK); /* NULL now: ignored */
    CHECK(a->SetFMUstate(c, s), fmi2Error); /* NULL */
    CHECK(a->Reset(c), fmi2OK);
    /* unsupported and wrong calls */
    fmi2Real r = 0;
    fmi2Integer order = 1;
    fmi2ValueReference vr = OUT_VR[0];
    CHECK(a->GetDirectionalDerivative(c, &vr, 1, IN_VR, 1, &r, &r), fmi2Error);
    CHECK(a->Reset(c), fmi2OK);
    CHECK(a->SetRealInputDerivatives(c, IN_VR, 1, &order, &r), fmi2Error);
    CHECK(a->Reset(c), fmi2OK);
    CHECK(a->GetRealOutputDerivatives(c, &vr, 1, &order, &r), fmi2Error);
    CHECK(a->CancelStep(c), fmi2Error);
    fmi2String str = NULL;
    CHECK(a->GetString(c, NULL, 0, NULL), fmi2OK);
    CHECK(a->SetString(c, NULL, 0, NULL), fmi2Error); /* in the error state */
    CHECK(a->GetStringStatus(c, fmi2DoStepStatus, &str), fmi2Error);
    CHECK(a->Reset(c), fmi2OK);
    /* a second run */
    CHECK(a->SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    CHECK(a->EnterInitializationMode(c), fmi2OK);
    CHECK(a->SetInteger(c, &ALG_VR, 1, &alg), fmi2OK);
    CHECK(a->ExitInitializationMode(c), fmi2OK);
    if (run(a, c, 0, 100, 1, 0) != h) die("second run after fmi2Reset differs");
    fmi2Status st;
    fmi2Integer ival;
    fmi2Boolean bval;
    CHECK(a->GetStatus(c, fmi2DoStepStatus, &st), fmi2Discard);
    CHECK(a->GetIntegerStatus(c, fmi2DoStepStatus, &ival), fmi2Discard);
    CHECK(a->GetBooleanStatus(c, fmi2Terminated, &bval), fmi2OK);
    CHECK(a->GetRealStatus(c, fmi2LastSuccessfulTime, &r), fmi2OK);
    CHECK(a->Terminate(c), fmi2OK);
    fmi2Real y[256];
    CHECK(a->GetReal(c, OUT_VR, N_OUT, y), fmi2OK);
    fmi2Boolean b;
    fmi2ValueReference b0 = 0;
    CHECK(a->GetBoolean(c, &b0, 1, &b), fmi2OK);
    a->FreeInstance(c); /* frees `leftover` too */
    a->FreeInstance(NULL);
    printf("tour_ok 1\nlog_messages %ld\n", log.messages);
    return 0;
}

static size_t parse_vrs(const char *s, fmi2ValueReference *out, size_t max) {
    size_t n = 0;
    for (char *end; *s && n < max; s = *end ? end + 1 : end) out[n++] = (fmi2ValueReference)strtoul(s, &end, 10);
    return n;
}

int main(int argc, char **argv) {
    /* Allocate stdout's buffer now, so that it does not show as growth between measurements. */
    printf("host 1\n");
    if (argc < 7) {
        fprintf(stderr, "usage: host LIB GUID INPUTS OUTPUTS ALGORITHM_VR steps N H | cycles N | threads | tour"
                        " | hash N ALG | save N ALG FILE | resume N ALG FILE\n");
        return 2;
    }
    FMU_GUID = argv[2];
    N_IN = parse_vrs(argv[3], IN_VR, 16);
    N_OUT = parse_vrs(argv[4], OUT_VR, 256);
    ALG_VR = (fmi2ValueReference)strtoul(argv[5], NULL, 10);
    Api a = load(argv[1]);
    const char *cmd = argv[6];
    int rc;
    if (!strcmp(cmd, "hash") && argc == 9)
        rc = cmd_hash(&a, atol(argv[7]), atoi(argv[8]));
    else if (!strcmp(cmd, "save") && argc == 10)
        rc = cmd_save(&a, atol(argv[7]), atoi(argv[8]), argv[9]);
    else if (!strcmp(cmd, "resume") && argc == 10)
        rc = cmd_resume(&a, atol(argv[7]), atoi(argv[8]), argv[9]);
#ifndef _WIN32
    else if (!strcmp(cmd, "steps") && argc == 9)
        rc = cmd_steps(&a, atol(argv[7]), atof(argv[8]));
    else if (!strcmp(cmd, "cycles") && argc == 8)
        rc = cmd_cycles(&a, atol(argv[7]));
    else if (!strcmp(cmd, "threads"))
        rc = cmd_threads(&a);
#endif
    else if (!strcmp(cmd, "tour"))
        rc = cmd_tour(&a);
    else
        die("unknown command");
    fflush(stdout);
    return rc;
}
