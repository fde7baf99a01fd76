/*
 * A co-simulation master for the three cdpr FMUs in plain C (C99), with no dependency but the
 * C library and the platform's loader: dlopen/dlsym on Linux, LoadLibrary/GetProcAddress on
 * Windows (the same file builds with gcc and with MinGW-w64).
 *
 * It loads CdprPlant, CdprController and CdprReference from unzipped FMU folders
 * (DIR/modelDescription.xml, DIR/binaries/<linux64|win64>/<modelIdentifier>.<so|dll>), reads
 * the value references by name from each modelDescription.xml, and runs the loop of
 * docs/fmu.md ("Timing"): at every communication point t_k = k*h
 *   1. read the reference outputs and the plant's pose_meas, pose_dot_meas;
 *   2. set the controller's inputs, read its tension;
 *   3. set the plant's tension and wrench_ext;
 *   4. step all three by h.
 * It writes the columns of `cdpr simulate`'s timeseries.csv and, with --compare, checks them
 * against such a file (the native loop run with --disturbance-sampling sample): every
 * signal within TOL times the size of its group (max(1, max |value|) over the group, as
 * tests/fmpy/cdpr_loop.py does). Exit status 0 only when every FMI call returned fmi2OK and
 * the comparison (if any) passed.
 *
 * --keep-loaded: do not unload the libraries at the end (instances are still freed). A Rust
 * cdylib never frees its statics (here the model tables, built once per load), so after
 * dlclose valgrind reports them as "definitely lost"; kept loaded they are "still
 * reachable", and what remains "definitely lost" is lost by the instances themselves.
 *
 * Usage: master [--duration T] [--step H] [--law N] [--out FILE] [--compare FILE]
 *               [--tol TOL] [--log] [--keep-loaded] PLANT_DIR CONTROLLER_DIR REFERENCE_DIR
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#define PLATFORM "win64"
#define LIB_SUFFIX ".dll"
typedef HMODULE lib_t;
static lib_t lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(lib_t l, const char *name) { return (void *)GetProcAddress(l, name); }
static void lib_close(lib_t l) { FreeLibrary(l); }
static const char *lib_error(void) {
    static char buf[64];
    snprintf(buf, sizeof buf, "Windows error %lu", (unsigned long)GetLastError());
    return buf;
}
static int absolute_path(const char *p, char *out, size_t n) {
    DWORD len = GetFullPathNameA(p, (DWORD)n, out, NULL);
    return len > 0 && len < n;
}
#else
#include <dlfcn.h>
#include <limits.h>
#define PLATFORM "linux64"
#define LIB_SUFFIX ".so"
typedef void *lib_t;
static lib_t lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *name) { return dlsym(l, name); }
static void lib_close(lib_t l) { dlclose(l); }
static const char *lib_error(void) { return dlerror(); }
static int absolute_path(const char *p, char *out, size_t n) {
    char buf[PATH_MAX];
    if (!realpath(p, buf) || strlen(buf) >= n) return 0;
    strcpy(out, buf);
    return 1;
}
#endif

/* ---- the FMI 2.0 types and functions this master calls (FMI 2.0.x, fmi2FunctionTypes.h) --- */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef const char *fmi2String;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef unsigned int fmi2ValueReference;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*fmi2InstantiateTYPE)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                             const fmi2CallbackFunctions *, fmi2Boolean,
                                             fmi2Boolean);
typedef void (*fmi2FreeInstanceTYPE)(fmi2Component);
typedef fmi2Status (*fmi2SetupExperimentTYPE)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                              fmi2Boolean, fmi2Real);
typedef fmi2Status (*fmi2ComponentTYPE)(fmi2Component);
typedef fmi2Status (*fmi2GetRealTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                      fmi2Real *);
typedef fmi2Status (*fmi2SetRealTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                      const fmi2Real *);
typedef fmi2Status (*fmi2SetIntegerTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                         const fmi2Integer *);
typedef fmi2Status (*fmi2DoStepTYPE)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

/* ---- errors ---------------------------------------------------------------------------- */
static int failures = 0;

static void fail(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "master: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    failures++;
}

static int log_all = 0, keep_loaded = 0;

/* The logger callback: warnings and errors always, everything with --log. */
static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    if (status == fmi2OK && !log_all) return;
    va_list ap;
    va_start(ap, message);
    fprintf(stderr, "[%s] %s (status %d): ", instance ? instance : "?",
            category ? category : "", (int)status);
    vfprintf(stderr, message ? message : "", ap);
    fprintf(stderr, "\n");
    va_end(ap);
}

/* ---- one FMU --------------------------------------------------------------------------- */
typedef struct {
    const char *name; /* instance name */
    char *xml;        /* modelDescription.xml */
    lib_t lib;
    fmi2Component c;
    fmi2InstantiateTYPE instantiate;
    fmi2FreeInstanceTYPE freeInstance;
    fmi2SetupExperimentTYPE setupExperiment;
    fmi2ComponentTYPE enterInitializationMode, exitInitializationMode, terminate;
    fmi2GetRealTYPE getReal;
    fmi2SetRealTYPE setReal;
    fmi2SetIntegerTYPE setInteger;
    fmi2DoStepTYPE doStep;
} Fmu;

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, len = 0, n;
    char *buf = malloc(cap);
    while (buf && (n = fread(buf + len, 1, cap - len - 1, f)) > 0) {
        len += n;
        if (cap - len - 1 == 0) {
            char *bigger = realloc(buf, cap *= 2);
            if (!bigger) {
                free(buf);
                buf = NULL;
            }
            buf = bigger;
        }
    }
    fclose(f);
    if (buf) buf[len] = '\0';
    return buf;
}

/* The value of attribute `key` in the start tag beginning at `tag` (copied into out). */
static int attribute(const char *tag, const char *key, char *out, size_t n) {
    const char *end = strchr(tag, '>');
    size_t klen = strlen(key);
    for (const char *p = tag; p && p < end; p = strchr(p + 1, ' ')) {
        const char *a = p + 1;
        if (strncmp(a, key, klen) == 0 && a[klen] == '=' && a[klen + 1] == '"') {
            const char *v = a + klen + 2, *q = strchr(v, '"');
            if (!q || (size_t)(q - v) >= n) return 0;
            memcpy(out, v, (size_t)(q - v));
            out[q - v] = '\0';
            return 1;
        }
    }
    return 0;
}

/* The value reference of the variable `name` (from <ScalarVariable name=... valueReference=...>). */
static fmi2ValueReference vr_of(const Fmu *f, const char *name) {
    char buf[256];
    for (const char *p = strstr(f->xml, "<ScalarVariable "); p; p = strstr(p + 1, "<ScalarVariable ")) {
        if (attribute(p, "name", buf, sizeof buf) && strcmp(buf, name) == 0 &&
            attribute(p, "valueReference", buf, sizeof buf))
            return (fmi2ValueReference)strtoul(buf, NULL, 10);
    }
    fail("%s: no variable '%s' in modelDescription.xml", f->name, name);
    return 0;
}

/* The value references of name[1..n]. */
static void vrs_of(const Fmu *f, const char *group, int n, fmi2ValueReference *out) {
    char name[128];
    for (int i = 0; i < n; i++) {
        snprintf(name, sizeof name, "%s[%d]", group, i + 1);
        out[i] = vr_of(f, name);
    }
}

static void *symbol(Fmu *f, const char *name) {
    void *s = lib_sym(f->lib, name);
    if (!s) fail("%s: no symbol %s", f->name, name);
    return s;
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* Load DIR/binaries/<platform>/<modelIdentifier><suffix> and instantiate it (Co-Simulation). */
static int load(Fmu *f, const char *name, const char *dir) {
    char path[4096], id[256], guid[256], uri[4200], abs[4096];
    memset(f, 0, sizeof *f);
    f->name = name;
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    if (!(f->xml = read_file(path))) {
        fail("cannot read %s", path);
        return 0;
    }
    const char *cs = strstr(f->xml, "<CoSimulation ");
    const char *root = strstr(f->xml, "<fmiModelDescription ");
    if (!cs || !root || !attribute(cs, "modelIdentifier", id, sizeof id) ||
        !attribute(root, "guid", guid, sizeof guid)) {
        fail("%s: no CoSimulation modelIdentifier or guid", path);
        return 0;
    }
    snprintf(path, sizeof path, "%s/binaries/" PLATFORM "/%s" LIB_SUFFIX, dir, id);
    if (!(f->lib = lib_open(path))) {
        fail("cannot load %s: %s", path, lib_error());
        return 0;
    }
    f->instantiate = (fmi2InstantiateTYPE)symbol(f, "fmi2Instantiate");
    f->freeInstance = (fmi2FreeInstanceTYPE)symbol(f, "fmi2FreeInstance");
    f->setupExperiment = (fmi2SetupExperimentTYPE)symbol(f, "fmi2SetupExperiment");
    f->enterInitializationMode = (fmi2ComponentTYPE)symbol(f, "fmi2EnterInitializationMode");
    f->exitInitializationMode = (fmi2ComponentTYPE)symbol(f, "fmi2ExitInitializationMode");
    f->terminate = (fmi2ComponentTYPE)symbol(f, "fmi2Terminate");
    f->getReal = (fmi2GetRealTYPE)symbol(f, "fmi2GetReal");
    f->setReal = (fmi2SetRealTYPE)symbol(f, "fmi2SetReal");
    f->setInteger = (fmi2SetIntegerTYPE)symbol(f, "fmi2SetInteger");
    f->doStep = (fmi2DoStepTYPE)symbol(f, "fmi2DoStep");
    if (failures) return 0;
    /* fmuResourceLocation: file URI of DIR/resources (file:///C:/... on Windows) */
    snprintf(path, sizeof path, "%s/resources", dir);
    if (!absolute_path(dir, abs, sizeof abs)) strcpy(abs, dir);
    snprintf(uri, sizeof uri, "file://%s%s/resources", abs[0] == '/' ? "" : "/", abs);
    for (char *p = uri; *p; p++)
        if (*p == '\\') *p = '/';
    f->c = f->instantiate(name, fmi2CoSimulation, guid, uri, &callbacks, 0, log_all);
    if (!f->c) {
        fail("%s: fmi2Instantiate failed", name);
        return 0;
    }
    return 1;
}

static void check(fmi2Status s, const Fmu *f, const char *call) {
    if (s != fmi2OK) fail("%s: %s returned status %d", f->name, call, (int)s);
}

static void unload(Fmu *f) {
    if (f->c) {
        check(f->terminate(f->c), f, "fmi2Terminate");
        f->freeInstance(f->c);
    }
    if (f->lib && !keep_loaded) lib_close(f->lib);
    free(f->xml);
}

/* ---- the time series: columns of cdpr simulate's timeseries.csv ------------------------- */
enum { AXES = 6, CABLES = 8 };
static const char *axes[AXES] = {"x", "y", "z", "phi", "theta", "psi"};

typedef struct {
    const char *prefix; /* CSV column prefix */
    int n;              /* columns */
} Group;

/* Column order of one output row (must match row_values below). */
static const Group groups[] = {
    {"time", 1},      {"pose", AXES},   {"pose_dot", AXES}, {"pose_meas", AXES},
    {"pose_dot_meas", AXES}, {"ref", AXES}, {"wrench", AXES}, {"sigma", AXES},
    {"alpha", AXES},  {"tension", CABLES}, {"wrench_ext", AXES},
};
enum { NGROUPS = sizeof groups / sizeof groups[0] };

static int ncols(void) {
    int n = 0;
    for (int g = 0; g < NGROUPS; g++) n += groups[g].n;
    return n;
}

static void column_name(int g, int i, char *out, size_t n) {
    if (groups[g].n == 1)
        snprintf(out, n, "%s", groups[g].prefix);
    else if (groups[g].n == CABLES)
        snprintf(out, n, "%s_%d", groups[g].prefix, i + 1);
    else
        snprintf(out, n, "%s_%s", groups[g].prefix, axes[i]);
}

/* ---- the native time series (CSV with a header row) ------------------------------------ */
typedef struct {
    int ncols, nrows;
    char **names;
    double *values; /* nrows x ncols */
} Table;

static void free_table(Table *t) {
    for (int i = 0; i < t->ncols; i++) free(t->names[i]);
    free(t->names);
    free(t->values);
}

static int read_csv(const char *path, Table *t) {
    char *text = read_file(path);
    memset(t, 0, sizeof *t);
    if (!text) {
        fail("cannot read %s", path);
        return 0;
    }
    char *line = text, *eol = strchr(line, '\n');
    if (eol) *eol = '\0';
    for (char *p = line; p;) {
        char *end = strchr(p, ',');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        while (len && (p[len - 1] == '\r' || p[len - 1] == ' ')) len--;
        t->names = realloc(t->names, sizeof(char *) * (size_t)(t->ncols + 1));
        t->names[t->ncols] = malloc(len + 1);
        memcpy(t->names[t->ncols], p, len);
        t->names[t->ncols++][len] = '\0';
        p = end ? end + 1 : NULL;
    }
    size_t cap = 1024;
    t->values = malloc(sizeof(double) * cap * (size_t)t->ncols);
    for (line = eol ? eol + 1 : NULL; line && *line; line = eol ? eol + 1 : NULL) {
        eol = strchr(line, '\n');
        if (eol) *eol = '\0';
        if ((size_t)t->nrows == cap)
            t->values = realloc(t->values, sizeof(double) * (cap *= 2) * (size_t)t->ncols);
        char *p = line;
        for (int c = 0; c < t->ncols; c++) {
            t->values[(size_t)t->nrows * (size_t)t->ncols + (size_t)c] = strtod(p, &p);
            if (*p == ',') p++;
        }
        t->nrows++;
    }
    free(text);
    return 1;
}

/* Compare the master's rows with the native table: every column of each group within
 * tol * max(1, max |native value| over the group's columns and the compared rows). */
static void compare(const double *rows, int nrows, const Table *native, double tol) {
    int stride = ncols();
    if (native->nrows < nrows) {
        fail("the native series has %d rows, the master %d", native->nrows, nrows);
        return;
    }
    int col = 0;
    for (int g = 0; g < NGROUPS; g++) {
        int idx[CABLES];
        char name[64];
        for (int i = 0; i < groups[g].n; i++) {
            column_name(g, i, name, sizeof name);
            idx[i] = -1;
            for (int c = 0; c < native->ncols; c++)
                if (strcmp(native->names[c], name) == 0) idx[i] = c;
            if (idx[i] < 0) {
                fail("the native series has no column %s", name);
                return;
            }
        }
        double size = 1.0, diff = 0.0;
        for (int r = 0; r < nrows; r++)
            for (int i = 0; i < groups[g].n; i++) {
                double v = native->values[(size_t)r * (size_t)native->ncols + (size_t)idx[i]];
                double d = fabs(rows[(size_t)r * (size_t)stride + (size_t)(col + i)] - v);
                if (fabs(v) > size) size = fabs(v);
                if (d > diff || d != d) diff = d;
            }
        int ok = diff <= tol * size;
        printf("  %-14s max |difference| %.3e  (size %.4g, %s)\n", groups[g].prefix, diff,
               size, ok ? "ok" : "TOO LARGE");
        if (!ok) fail("%s differs from the native loop by %.3e > %.1e * %.4g", groups[g].prefix,
                      diff, tol, size);
        col += groups[g].n;
    }
}

/* ---- main ------------------------------------------------------------------------------ */
static void usage(void) {
    fprintf(stderr, "usage: master [--duration T] [--step H] [--law N] [--out FILE] "
                    "[--compare FILE] [--tol TOL] [--log] [--keep-loaded] PLANT_DIR CONTROLLER_DIR "
                    "REFERENCE_DIR\n");
}

int main(int argc, char **argv) {
    double duration = 10.0, te = 1e-3, tol = 1e-9;
    int law = 1;
    const char *out = NULL, *native_csv = NULL, *dirs[3];
    int ndirs = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has = i + 1 < argc;
        if (strcmp(a, "--duration") == 0 && has) duration = atof(argv[++i]);
        else if (strcmp(a, "--step") == 0 && has) te = atof(argv[++i]);
        else if (strcmp(a, "--law") == 0 && has) law = atoi(argv[++i]);
        else if (strcmp(a, "--out") == 0 && has) out = argv[++i];
        else if (strcmp(a, "--compare") == 0 && has) native_csv = argv[++i];
        else if (strcmp(a, "--tol") == 0 && has) tol = atof(argv[++i]);
        else if (strcmp(a, "--log") == 0) log_all = 1;
        else if (strcmp(a, "--keep-loaded") == 0) keep_loaded = 1;
        else if (a[0] != '-' && ndirs < 3) dirs[ndirs++] = a;
        else {
            usage();
            return 2;
        }
    }
    if (ndirs != 3 || !(te > 0) || !(duration >= 0)) {
        usage();
        return 2;
    }

    Fmu plant, ctrl, ref;
    int loaded = load(&plant, "plant", dirs[0]) & load(&ctrl, "controller", dirs[1]) &
                 load(&ref, "reference", dirs[2]);
    long n = lround(duration / te);
    int stride = ncols();
    double *rows = NULL;
    long k = 0;
    if (loaded) {
        /* value references, by name */
        fmi2ValueReference p_meas[AXES], p_dmeas[AXES], p_pose[AXES], p_dot[AXES],
            p_tension[CABLES], p_wext[AXES];
        fmi2ValueReference c_meas[AXES], c_dmeas[AXES], c_ref[3][AXES], c_tension[CABLES],
            c_wrench[AXES], c_sigma[AXES], c_alpha[AXES];
        fmi2ValueReference r_out[4][AXES];
        static const char *ref_groups[3] = {"pose_ref", "pose_dot_ref", "pose_ddot_ref"};
        vrs_of(&plant, "pose_meas", AXES, p_meas);
        vrs_of(&plant, "pose_dot_meas", AXES, p_dmeas);
        vrs_of(&plant, "pose", AXES, p_pose);
        vrs_of(&plant, "pose_dot", AXES, p_dot);
        vrs_of(&plant, "tension", CABLES, p_tension);
        vrs_of(&plant, "wrench_ext", AXES, p_wext);
        vrs_of(&ctrl, "pose_meas", AXES, c_meas);
        vrs_of(&ctrl, "pose_dot_meas", AXES, c_dmeas);
        for (int g = 0; g < 3; g++) {
            vrs_of(&ctrl, ref_groups[g], AXES, c_ref[g]);
            vrs_of(&ref, ref_groups[g], AXES, r_out[g]);
        }
        vrs_of(&ref, "wrench_ext", AXES, r_out[3]);
        vrs_of(&ctrl, "tension", CABLES, c_tension);
        vrs_of(&ctrl, "wrench", AXES, c_wrench);
        vrs_of(&ctrl, "sigma", AXES, c_sigma);
        vrs_of(&ctrl, "alpha", AXES, c_alpha);
        fmi2ValueReference vr_law = vr_of(&ctrl, "law"), vr_te = vr_of(&ctrl, "sample_period");

        /* initialization: plant and reference with their defaults, the controller with
         * law and sample_period = the communication step */
        Fmu *all[3] = {&plant, &ctrl, &ref};
        for (int i = 0; i < 3 && !failures; i++) {
            check(all[i]->setupExperiment(all[i]->c, 0, 0.0, 0.0, 0, 0.0), all[i],
                  "fmi2SetupExperiment");
            if (all[i] == &ctrl) {
                check(ctrl.setInteger(ctrl.c, &vr_law, 1, &law), &ctrl, "fmi2SetInteger(law)");
                check(ctrl.setReal(ctrl.c, &vr_te, 1, &te), &ctrl, "fmi2SetReal(sample_period)");
            }
            check(all[i]->enterInitializationMode(all[i]->c), all[i], "fmi2EnterInitializationMode");
            check(all[i]->exitInitializationMode(all[i]->c), all[i], "fmi2ExitInitializationMode");
        }

        rows = malloc(sizeof(double) * (size_t)(n + 1) * (size_t)stride);
        for (k = 0; k <= n && !failures; k++) {
            double t = (double)k * te;
            double r[4][AXES], meas[AXES], dmeas[AXES], tension[CABLES];
            double *row = rows + (size_t)k * (size_t)stride;
            /* 1. reference outputs, plant measurements */
            for (int g = 0; g < 4; g++) check(ref.getReal(ref.c, r_out[g], AXES, r[g]), &ref, "fmi2GetReal");
            check(plant.getReal(plant.c, p_meas, AXES, meas), &plant, "fmi2GetReal");
            check(plant.getReal(plant.c, p_dmeas, AXES, dmeas), &plant, "fmi2GetReal");
            /* 2. controller inputs, then its tension */
            check(ctrl.setReal(ctrl.c, c_meas, AXES, meas), &ctrl, "fmi2SetReal");
            check(ctrl.setReal(ctrl.c, c_dmeas, AXES, dmeas), &ctrl, "fmi2SetReal");
            for (int g = 0; g < 3; g++) check(ctrl.setReal(ctrl.c, c_ref[g], AXES, r[g]), &ctrl, "fmi2SetReal");
            check(ctrl.getReal(ctrl.c, c_tension, CABLES, tension), &ctrl, "fmi2GetReal");
            /* the row: time, pose, pose_dot, pose_meas, pose_dot_meas, ref, wrench, sigma,
             * alpha, tension, wrench_ext */
            double *v = row;
            *v++ = t;
            check(plant.getReal(plant.c, p_pose, AXES, v), &plant, "fmi2GetReal"), v += AXES;
            check(plant.getReal(plant.c, p_dot, AXES, v), &plant, "fmi2GetReal"), v += AXES;
            memcpy(v, meas, sizeof meas), v += AXES;
            memcpy(v, dmeas, sizeof dmeas), v += AXES;
            memcpy(v, r[0], sizeof r[0]), v += AXES;
            check(ctrl.getReal(ctrl.c, c_wrench, AXES, v), &ctrl, "fmi2GetReal"), v += AXES;
            check(ctrl.getReal(ctrl.c, c_sigma, AXES, v), &ctrl, "fmi2GetReal"), v += AXES;
            check(ctrl.getReal(ctrl.c, c_alpha, AXES, v), &ctrl, "fmi2GetReal"), v += AXES;
            memcpy(v, tension, sizeof tension), v += CABLES;
            memcpy(v, r[3], sizeof r[3]);
            if (k == n) break;
            /* 3. plant inputs */
            check(plant.setReal(plant.c, p_tension, CABLES, tension), &plant, "fmi2SetReal");
            check(plant.setReal(plant.c, p_wext, AXES, r[3]), &plant, "fmi2SetReal");
            /* 4. step all three */
            check(ref.doStep(ref.c, t, te, 1), &ref, "fmi2DoStep");
            check(ctrl.doStep(ctrl.c, t, te, 1), &ctrl, "fmi2DoStep");
            check(plant.doStep(plant.c, t, te, 1), &plant, "fmi2DoStep");
        }
    }
    unload(&plant);
    unload(&ctrl);
    unload(&ref);
    if (!loaded || failures) {
        free(rows);
        fprintf(stderr, "master: FAILED (%d errors)\n", failures);
        return 1;
    }
    long nrows = n + 1;
    printf("master (" PLATFORM "): %ld steps of %g s, law %d\n", n, te, law);

    if (out) {
        FILE *f = fopen(out, "w");
        if (!f) {
            fail("cannot write %s", out);
        } else {
            char name[64];
            for (int g = 0, first = 1; g < NGROUPS; g++)
                for (int i = 0; i < groups[g].n; i++, first = 0) {
                    column_name(g, i, name, sizeof name);
                    fprintf(f, "%s%s", first ? "" : ",", name);
                }
            fprintf(f, "\n");
            for (long r = 0; r < nrows; r++)
                for (int c = 0; c < stride; c++)
                    fprintf(f, "%.17g%c", rows[(size_t)r * (size_t)stride + (size_t)c],
                            c + 1 == stride ? '\n' : ',');
            fclose(f);
            printf("wrote %s\n", out);
        }
    }
    if (native_csv) {
        Table native;
        if (read_csv(native_csv, &native)) {
            printf("compared with %s (%ld rows), tolerance %g relative:\n", native_csv, nrows, tol);
            compare(rows, (int)nrows, &native, tol);
        }
        free_table(&native);
    }
    free(rows);
    if (failures) {
        fprintf(stderr, "master: FAILED (%d errors)\n", failures);
        return 1;
    }
    printf("master: ok\n");
    return 0;
}
