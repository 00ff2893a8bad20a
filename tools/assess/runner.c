/* The fast runner of the assessment: drives the packed FMU's library through its C API, one
 * run per process, as an FMI 2.0 co-simulation master with a fixed communication step.
 * Compiled by tools/assess/runner.py with the system C compiler:
 *
 *     cc -O2 -std=gnu11 -o runner tools/assess/runner.c -ldl
 *
 * Usage: runner CASE_FILE. The case file is text, one directive a line:
 *
 *     so PATH             the FMU's shared library (binaries/linux64/MotionCueing.so)
 *     guid GUID           its guid
 *     uri URI             fmuResourceLocation (file:///.../resources)
 *     dt SECONDS          communication step
 *     steps N             number of steps
 *     real VR VALUE       a Real parameter, set in initialisation mode (%.17g)
 *     int VR VALUE        an Integer or Enumeration parameter
 *     bool VR 0|1         a Boolean parameter
 *     string VR TEXT      a String parameter: TEXT is the rest of the line after one space
 *                         (may be empty; no newline), set with fmi2SetString
 *     inputs VR...        the Real inputs, in the column order of the input file
 *     outreal VR...       the Real outputs recorded
 *     outbool VR...       the Boolean outputs recorded (as 0.0 / 1.0)
 *     input PATH          N+1 rows of len(inputs) doubles (native order): the input at t_k
 *     output PATH         written: N+1 rows of len(outreal)+len(outbool) doubles
 *
 * Row 0 is read after fmi2ExitInitializationMode with input row 0 set in initialisation mode;
 * for k = 0..N-1: fmi2SetReal(input row k), fmi2DoStep(t_k, dt), then row k+1 is read at
 * t_{k+1} = (k+1) dt — the order fmpy's simulate_fmu uses. Any fmi2Error or fmi2Fatal ends the
 * run: the message is printed on stderr and the exit code is 3. Warnings are printed on stderr
 * (the first 20) and the run goes on.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../include/fmi2.h"

static int warnings;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    (void)name;
    if (status == 0) return;
    if (status == 1 && ++warnings > 20) return;
    char buf[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    fprintf(stderr, "fmu %s (status %d): %s\n", category, status, buf);
}

static void *cb_calloc(size_t k, size_t n) { return calloc(k, n); }

static void die(const char *what, const char *detail) {
    fprintf(stderr, "runner: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    exit(2);
}

#define MAXV 256
#define MAXS 16

typedef struct {
    size_t n;
    fmi2ValueReference vr[MAXV];
} VrList;

static void parse_vrs(char *rest, VrList *l) {
    l->n = 0;
    for (char *tok = strtok(rest, " \t\n"); tok; tok = strtok(NULL, " \t\n")) {
        if (l->n == MAXV) die("too many value references", NULL);
        l->vr[l->n++] = (fmi2ValueReference)strtoul(tok, NULL, 10);
    }
}

int main(int argc, char **argv) {
    if (argc != 2) die("usage: runner CASE_FILE", NULL);
    FILE *cf = fopen(argv[1], "r");
    if (!cf) die("cannot open the case file", argv[1]);
    char so[4096] = "", guid[256] = "", uri[4096] = "", in_path[4096] = "", out_path[4096] = "";
    double dt = 0.0;
    long steps = -1;
    VrList inputs = {0}, outreal = {0}, outbool = {0};
    VrList preal = {0}, pint = {0}, pbool = {0};
    double real_v[MAXV];
    int int_v[MAXV], bool_v[MAXV];
    VrList pstr = {0};
    static char str_buf[MAXS][4097];
    fmi2String str_v[MAXS];
    char line[16384];
    while (fgets(line, sizeof line, cf)) {
        char key[32];
        int used = 0;
        if (sscanf(line, "%31s %n", key, &used) != 1) continue;
        char *rest = line + used;
        rest[strcspn(rest, "\n")] = 0;
        if (!strcmp(key, "so")) snprintf(so, sizeof so, "%s", rest);
        else if (!strcmp(key, "guid")) snprintf(guid, sizeof guid, "%s", rest);
        else if (!strcmp(key, "uri")) snprintf(uri, sizeof uri, "%s", rest);
        else if (!strcmp(key, "input")) snprintf(in_path, sizeof in_path, "%s", rest);
        else if (!strcmp(key, "output")) snprintf(out_path, sizeof out_path, "%s", rest);
        else if (!strcmp(key, "dt")) dt = strtod(rest, NULL);
        else if (!strcmp(key, "steps")) steps = strtol(rest, NULL, 10);
        else if (!strcmp(key, "inputs")) parse_vrs(rest, &inputs);
        else if (!strcmp(key, "outreal")) parse_vrs(rest, &outreal);
        else if (!strcmp(key, "outbool")) parse_vrs(rest, &outbool);
        else if (!strcmp(key, "string")) {
            char *end = NULL;
            unsigned long vr = strtoul(rest, &end, 10);
            if (end == rest) die("bad string parameter line", line);
            if (*end == ' ') end++;
            if (pstr.n == MAXS) die("too many String parameters", NULL);
            if (strlen(end) >= sizeof str_buf[0]) die("a String parameter is too long", NULL);
            snprintf(str_buf[pstr.n], sizeof str_buf[0], "%s", end);
            str_v[pstr.n] = str_buf[pstr.n];
            pstr.vr[pstr.n++] = (fmi2ValueReference)vr;
        }
        else if (!strcmp(key, "real") || !strcmp(key, "int") || !strcmp(key, "bool")) {
            unsigned vr;
            double v;
            if (sscanf(rest, "%u %lf", &vr, &v) != 2) die("bad parameter line", line);
            if (key[0] == 'r') {
                if (preal.n == MAXV) die("too many parameters", NULL);
                preal.vr[preal.n] = vr;
                real_v[preal.n++] = v;
            } else if (key[0] == 'i') {
                if (pint.n == MAXV) die("too many parameters", NULL);
                pint.vr[pint.n] = vr;
                int_v[pint.n++] = (int)v;
            } else {
                if (pbool.n == MAXV) die("too many parameters", NULL);
                pbool.vr[pbool.n] = vr;
                bool_v[pbool.n++] = v != 0.0;
            }
        } else die("unknown directive", key);
    }
    fclose(cf);
    if (!so[0] || !in_path[0] || !out_path[0] || !(dt > 0.0) || steps < 0)
        die("the case file needs so, input, output, dt and steps", NULL);

    void *h = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!h) die("dlopen", dlerror());
#define SYM(f)                                                           \
    fmi2##f##TYPE *f = (fmi2##f##TYPE *)dlsym(h, "fmi2" #f);                \
    if (!f) die("missing symbol", "fmi2" #f);
    SYM(Instantiate)
    SYM(FreeInstance)
    SYM(SetupExperiment)
    SYM(EnterInitializationMode)
    SYM(ExitInitializationMode)
    SYM(Terminate)
    SYM(SetReal)
    SYM(GetReal)
    SYM(SetInteger)
    SYM(SetBoolean)
    SYM(SetString)
    SYM(GetBoolean)
    SYM(DoStep)
#undef SYM

    size_t ni = inputs.n, nr = outreal.n, nb = outbool.n, nout = nr + nb;
    size_t rows = (size_t)steps + 1;
    double *in = malloc(rows * (ni ? ni : 1) * sizeof(double));
    double *out = malloc(rows * (nout ? nout : 1) * sizeof(double));
    fmi2Boolean bools[MAXV];
    if (!in || !out) die("out of memory", NULL);
    FILE *fi = fopen(in_path, "rb");
    if (!fi) die("cannot open the input file", in_path);
    if (fread(in, sizeof(double), rows * ni, fi) != rows * ni)
        die("the input file is shorter than (steps+1) x inputs doubles", in_path);
    fclose(fi);

    fmi2CallbackFunctions cb = {logger, cb_calloc, free, NULL, NULL};
    fmi2Component c = Instantiate("assess", fmi2CoSimulation, guid, uri[0] ? uri : NULL, &cb, 0, 0);
    if (!c) die("fmi2Instantiate returned NULL", NULL);
    fmi2Status s = fmi2OK;
#define CHECK(call, what)                                                       \
    do {                                                                        \
        s = (call);                                                             \
        if (s > 1) {                                                            \
            fprintf(stderr, "runner: %s returned status %d at step %ld\n", what, s, k); \
            return 3;                                                           \
        }                                                                       \
    } while (0)
    long k = -1;
    CHECK(SetupExperiment(c, 0, 0.0, 0.0, 1, dt * (double)steps), "fmi2SetupExperiment");
    CHECK(EnterInitializationMode(c), "fmi2EnterInitializationMode");
    if (pint.n) CHECK(SetInteger(c, pint.vr, pint.n, int_v), "fmi2SetInteger (parameters)");
    if (pbool.n) CHECK(SetBoolean(c, pbool.vr, pbool.n, bool_v), "fmi2SetBoolean (parameters)");
    if (preal.n) CHECK(SetReal(c, preal.vr, preal.n, real_v), "fmi2SetReal (parameters)");
    if (pstr.n) CHECK(SetString(c, pstr.vr, pstr.n, str_v), "fmi2SetString (parameters)");
    if (ni) CHECK(SetReal(c, inputs.vr, ni, in), "fmi2SetReal (inputs)");
    CHECK(ExitInitializationMode(c), "fmi2ExitInitializationMode");
    for (k = 0;; k++) {
        double *row = out + (size_t)k * nout;
        if (nr) CHECK(GetReal(c, outreal.vr, nr, row), "fmi2GetReal");
        if (nb) {
            CHECK(GetBoolean(c, outbool.vr, nb, bools), "fmi2GetBoolean");
            for (size_t j = 0; j < nb; j++) row[nr + j] = bools[j] ? 1.0 : 0.0;
        }
        if (k == steps) break;
        if (ni) CHECK(SetReal(c, inputs.vr, ni, in + (size_t)k * ni), "fmi2SetReal (inputs)");
        CHECK(DoStep(c, dt * (double)k, dt, 1), "fmi2DoStep");
    }
    Terminate(c);
    FreeInstance(c);
    FILE *fo = fopen(out_path, "wb");
    if (!fo) die("cannot write the output file", out_path);
    if (fwrite(out, sizeof(double), rows * nout, fo) != rows * nout) die("short write", out_path);
    fclose(fo);
    free(in);
    free(out);
    return 0;
}
