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
 * --seed N: set the plant's noise_seed to N before initialization (scripts/montecarlo runs
 * the loop for many seeds).
 *
 * --timing: instead of the loop above, the step sequences of tests/fmpy/test_timing.py (0.5 ms,
 * 2.5 ms, irregular 0.3/0.7/1.0/1.5 ms, a stop time off the grid, an event-split step) for the
 * loop and for the plant and the reference alone, over --duration (default 2 s), and the
 * invalid-parameter cases; see "--timing" below.
 *
 * FMI 3.0: an FMU folder whose modelDescription.xml says fmiVersion="3.0" is loaded through
 * the FMI 3.0 API (binaries/<x86_64-linux|x86_64-windows>/, fmi3InstantiateCoSimulation, the
 * arrays such as `tension` read and set with one value reference and nValues = m, the
 * structural parameter `cables` giving m), in the same loop and order. --event-mode: an FMU
 * of hasEventMode="true" (the controller) is instantiated with eventModeUsed; at each
 * communication point where its last fmi3DoStep set eventHandlingNeeded (a sample), the
 * master enters Event Mode, sets its inputs, calls fmi3UpdateDiscreteStates until done, reads
 * its outputs and enters Step Mode before fmi3DoStep. --timing is FMI 2.0 only.
 *
 * A plant with drives (a `motor_torque[1]` input: an FMU packed for a robot with a [drive]
 * section) is also wired plant.winch_speed[1..m] → controller.winch_speed in step 2 and
 * controller.motor_torque[1..m] → plant.motor_torque in step 3 (the controller's actuation
 * is the FMU's default, 2 = motor torques), as tests/fmpy/cdpr_loop.py does.
 *
 * --cables: the controller from the cable sensors: only plant.cable_length_meas[1..m] →
 * controller.cable_length_meas and plant.cable_speed_meas[1..m] → controller.cable_speed_meas
 * are wired (no pose), the controller's measurement = 2, the plant's encoder noise that of
 * tests/data/paper-cable-lengths.toml (ENCODERS below); the pose_meas columns are then not
 * compared (the native series holds the controller's measurement, forward kinematics).
 *
 * Usage: master [--duration T] [--step H] [--law N] [--seed N] [--out FILE] [--compare FILE]
 *               [--tol TOL] [--log] [--keep-loaded] [--timing] [--cables] [--event-mode]
 *               PLANT_DIR CONTROLLER_DIR REFERENCE_DIR
 */
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#define PLATFORM "win64"
#define PLATFORM3 "x86_64-windows" /* the FMI 3.0 platform tuple */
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
#define PLATFORM3 "x86_64-linux"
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
typedef fmi2Status (*fmi2GetIntegerTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                         fmi2Integer *);
typedef fmi2Status (*fmi2DoStepTYPE)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

/* ---- the FMI 3.0 types and functions the loop calls (FMI 3.0, fmi3FunctionTypes.h) ------ */
typedef void *fmi3Instance;
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef void (*fmi3LogMessageCallback)(void *, fmi3Status, const char *, const char *);
typedef void (*fmi3IntermediateUpdateCallback)(void *, double, bool, bool, bool, bool, bool *,
                                               double *);
typedef fmi3Instance (*fmi3InstantiateCoSimulationTYPE)(
    const char *instanceName, const char *instantiationToken, const char *resourcePath,
    bool visible, bool loggingOn, bool eventModeUsed, bool earlyReturnAllowed,
    const fmi2ValueReference *requiredIntermediateVariables, size_t nRequired,
    void *instanceEnvironment, fmi3LogMessageCallback logMessage,
    fmi3IntermediateUpdateCallback intermediateUpdate);
typedef void (*fmi3FreeInstanceTYPE)(fmi3Instance);
typedef fmi3Status (*fmi3EnterInitializationModeTYPE)(fmi3Instance, bool, double, double, bool,
                                                      double);
typedef fmi3Status (*fmi3InstanceTYPE)(fmi3Instance);
typedef fmi3Status (*fmi3GetFloat64TYPE)(fmi3Instance, const fmi2ValueReference *, size_t,
                                         double *, size_t);
typedef fmi3Status (*fmi3SetFloat64TYPE)(fmi3Instance, const fmi2ValueReference *, size_t,
                                         const double *, size_t);
typedef fmi3Status (*fmi3GetInt32TYPE)(fmi3Instance, const fmi2ValueReference *, size_t,
                                       int32_t *, size_t);
typedef fmi3Status (*fmi3SetInt32TYPE)(fmi3Instance, const fmi2ValueReference *, size_t,
                                       const int32_t *, size_t);
typedef fmi3Status (*fmi3DoStepTYPE)(fmi3Instance, double, double, bool, bool *, bool *, bool *,
                                     double *);
typedef fmi3Status (*fmi3UpdateDiscreteStatesTYPE)(fmi3Instance, bool *, bool *, bool *, bool *,
                                                   bool *, double *);

/* ---- errors ---------------------------------------------------------------------------- */
static int failures = 0;

static void fail(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fflush(stdout);
    fprintf(stderr, "master: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    failures++;
}

static int log_all = 0, keep_loaded = 0;

/* The messages logged since clear_log() (the invalid-parameter cases look for theirs); while
 * `expecting` they are not printed (the cases print what they checked). */
static char logged[16384];
static size_t logged_len = 0;
static int expecting = 0;

static void clear_log(void) {
    logged_len = 0;
    logged[0] = '\0';
}

/* The logger callback: warnings and errors always, everything with --log. */
static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    char text[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(text, sizeof text, message ? message : "", ap);
    va_end(ap);
    size_t len = strlen(text);
    if (logged_len + len + 2 < sizeof logged) {
        memcpy(logged + logged_len, text, len);
        logged_len += len;
        logged[logged_len++] = '\n';
        logged[logged_len] = '\0';
    }
    if ((status == fmi2OK && !log_all) || (expecting && !log_all)) return;
    fprintf(stderr, "[%s] %s (status %d): %s\n", instance ? instance : "?",
            category ? category : "", (int)status, text);
}

/* The FMI 3.0 logger callback: as the FMI 2.0 one (the instance named by the environment). */
static void logger3(void *env, fmi3Status status, const char *category, const char *message) {
    logger(NULL, (const char *)env, (fmi2Status)status, category, "%s", message ? message : "");
}

/* ---- one FMU --------------------------------------------------------------------------- */
/* The calls the loop makes, X2(type, field of Fmu, symbol) of FMI 2.0 and X3(...) of FMI
 * 3.0, in the order they are looked up: FIELD declares them in Fmu, LOAD looks one version's
 * up in the loaded library (symbol()), SKIP passes over the other's. */
#define FMI_CALLS(X2, X3)                                                                   \
    X2(fmi2InstantiateTYPE, instantiate, fmi2Instantiate)                                       \
    X2(fmi2FreeInstanceTYPE, freeInstance, fmi2FreeInstance)                                    \
    X2(fmi2SetupExperimentTYPE, setupExperiment, fmi2SetupExperiment)                           \
    X2(fmi2ComponentTYPE, enterInitializationMode, fmi2EnterInitializationMode)                 \
    X2(fmi2ComponentTYPE, exitInitializationMode, fmi2ExitInitializationMode)                   \
    X2(fmi2ComponentTYPE, terminate, fmi2Terminate)                                             \
    X2(fmi2GetRealTYPE, getReal, fmi2GetReal)                                                   \
    X2(fmi2SetRealTYPE, setReal, fmi2SetReal)                                                   \
    X2(fmi2SetIntegerTYPE, setInteger, fmi2SetInteger)                                          \
    X2(fmi2GetIntegerTYPE, getInteger, fmi2GetInteger)                                          \
    X2(fmi2ComponentTYPE, reset, fmi2Reset)                                                     \
    X2(fmi2DoStepTYPE, doStep, fmi2DoStep)                                                      \
    X3(fmi3InstantiateCoSimulationTYPE, instantiate3, fmi3InstantiateCoSimulation)              \
    X3(fmi3FreeInstanceTYPE, freeInstance3, fmi3FreeInstance)                                   \
    X3(fmi3EnterInitializationModeTYPE, enterInitializationMode3, fmi3EnterInitializationMode)  \
    X3(fmi3InstanceTYPE, exitInitializationMode3, fmi3ExitInitializationMode)                   \
    X3(fmi3InstanceTYPE, terminate3, fmi3Terminate)                                             \
    X3(fmi3InstanceTYPE, enterEventMode3, fmi3EnterEventMode)                                   \
    X3(fmi3InstanceTYPE, enterStepMode3, fmi3EnterStepMode)                                     \
    X3(fmi3GetFloat64TYPE, getFloat64, fmi3GetFloat64)                                          \
    X3(fmi3SetFloat64TYPE, setFloat64, fmi3SetFloat64)                                          \
    X3(fmi3GetInt32TYPE, getInt32, fmi3GetInt32)                                                \
    X3(fmi3SetInt32TYPE, setInt32, fmi3SetInt32)                                                \
    X3(fmi3DoStepTYPE, doStep3, fmi3DoStep)                                                     \
    X3(fmi3UpdateDiscreteStatesTYPE, updateDiscreteStates3, fmi3UpdateDiscreteStates)
#define FIELD(type, field, name) type field;
#define LOAD(type, field, name) f->field = (type)symbol(f, #name);
#define SKIP(type, field, name)
typedef struct {
    const char *name; /* instance name */
    char *xml;        /* modelDescription.xml */
    lib_t lib;
    fmi2Component c;
    FMI_CALLS(FIELD, SKIP)
    char guid[256], uri[4200]; /* for further instances (--timing) */
    /* FMI 3.0 (a modelDescription.xml of fmiVersion="3.0"): the loop's calls; with
     * event_mode (--event-mode, an FMU of hasEventMode="true") the instance is in Event Mode
     * while in_event, and pending says that the last fmi3DoStep ended on an event */
    int v3, event_mode, in_event, pending;
    FMI_CALLS(SKIP, FIELD)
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
/* The start tag of the variable `name` (FMI 2.0: a ScalarVariable; FMI 3.0: an element of
 * ModelVariables, e.g. <Float64 name="tension" ...>), or NULL. */
static const char *variable_tag(const Fmu *f, const char *name) {
    char buf[256];
    if (!f->v3) {
        for (const char *p = strstr(f->xml, "<ScalarVariable "); p; p = strstr(p + 1, "<ScalarVariable "))
            if (attribute(p, "name", buf, sizeof buf) && strcmp(buf, name) == 0) return p;
        return NULL;
    }
    const char *vars = strstr(f->xml, "<ModelVariables>"), *end = strstr(f->xml, "</ModelVariables>");
    for (const char *p = vars ? strchr(vars + 1, '<') : NULL; p && p < end; p = strchr(p + 1, '<'))
        if (p[1] != '/' && attribute(p, "name", buf, sizeof buf) && strcmp(buf, name) == 0) return p;
    return NULL;
}

static fmi2ValueReference vr_of(const Fmu *f, const char *name) {
    char buf[64];
    const char *tag = variable_tag(f, name);
    if (tag && attribute(tag, "valueReference", buf, sizeof buf))
        return (fmi2ValueReference)strtoul(buf, NULL, 10);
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

static int event_mode_wanted = 0; /* --event-mode */

static int load3(Fmu *f, const char *dir, const char *cs, const char *root);

/* Open DIR/binaries/<platform>/<id><suffix> into f->lib. */
static int open_binary(Fmu *f, const char *dir, const char *platform, const char *id) {
    char path[4096];
    snprintf(path, sizeof path, "%s/binaries/%s/%s" LIB_SUFFIX, dir, platform, id);
    if (!(f->lib = lib_open(path))) {
        fail("cannot load %s: %s", path, lib_error());
        return 0;
    }
    return 1;
}

/* Load DIR/binaries/<platform>/<modelIdentifier><suffix> and instantiate it (Co-Simulation);
 * an FMI 3.0 description (fmiVersion="3.0") is loaded by load3. */
static int load(Fmu *f, const char *name, const char *dir) {
    char path[4096], id[256], abs[4096];
    char *guid = f->guid, *uri = f->uri;
    memset(f, 0, sizeof *f);
    f->name = name;
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    if (!(f->xml = read_file(path))) {
        fail("cannot read %s", path);
        return 0;
    }
    const char *cs = strstr(f->xml, "<CoSimulation ");
    const char *root = strstr(f->xml, "<fmiModelDescription ");
    char version[16];
    if (root && attribute(root, "fmiVersion", version, sizeof version) &&
        strcmp(version, "3.0") == 0)
        return load3(f, dir, cs, root);
    if (!cs || !root || !attribute(cs, "modelIdentifier", id, sizeof id) ||
        !attribute(root, "guid", guid, sizeof f->guid)) {
        fail("%s: no CoSimulation modelIdentifier or guid", path);
        return 0;
    }
    if (!open_binary(f, dir, PLATFORM, id)) return 0;
    FMI_CALLS(LOAD, SKIP)
    if (failures) return 0;
    /* fmuResourceLocation: file URI of DIR/resources (file:///C:/... on Windows) */
    snprintf(path, sizeof path, "%s/resources", dir);
    if (!absolute_path(dir, abs, sizeof abs)) strcpy(abs, dir);
    snprintf(uri, sizeof f->uri, "file://%s%s/resources", abs[0] == '/' ? "" : "/", abs);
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

/* load() for FMI 3.0: DIR/binaries/<x86_64-linux|x86_64-windows>/<modelIdentifier><suffix>,
 * fmi3InstantiateCoSimulation with the resources folder's path (with its trailing separator)
 * and, with --event-mode on an FMU that has one, eventModeUsed (earlyReturnAllowed false). */
static int load3(Fmu *f, const char *dir, const char *cs, const char *root) {
    char id[256], abs[4096], has_event_mode[8] = "";
    f->v3 = 1;
    if (!cs || !attribute(cs, "modelIdentifier", id, sizeof id) ||
        !attribute(root, "instantiationToken", f->guid, sizeof f->guid)) {
        fail("%s: no CoSimulation modelIdentifier or instantiationToken", dir);
        return 0;
    }
    attribute(cs, "hasEventMode", has_event_mode, sizeof has_event_mode);
    f->event_mode = event_mode_wanted && strcmp(has_event_mode, "true") == 0;
    if (!open_binary(f, dir, PLATFORM3, id)) return 0;
    FMI_CALLS(SKIP, LOAD)
    if (failures) return 0;
    if (!absolute_path(dir, abs, sizeof abs)) strcpy(abs, dir);
#ifdef _WIN32
    snprintf(f->uri, sizeof f->uri, "%s\\resources\\", abs);
#else
    snprintf(f->uri, sizeof f->uri, "%s/resources/", abs);
#endif
    f->c = f->instantiate3(f->name, f->guid, f->uri, false, log_all != 0, f->event_mode != 0,
                           false, NULL, 0, (void *)f->name, logger3, NULL);
    if (!f->c) {
        fail("%s: fmi3InstantiateCoSimulation failed", f->name);
        return 0;
    }
    return 1;
}

static void unload(Fmu *f) {
    if (f->c && f->v3) {
        check((fmi2Status)f->terminate3(f->c), f, "fmi3Terminate");
        f->freeInstance3(f->c);
        f->c = NULL;
    }
    if (f->c) {
        check(f->terminate(f->c), f, "fmi2Terminate");
        f->freeInstance(f->c);
    }
    if (f->lib && !keep_loaded) lib_close(f->lib);
    free(f->xml);
}

/* ---- the time series: columns of cdpr simulate's timeseries.csv ------------------------- */
/* CABLES: the paper FMUs' cables (the --timing cases are written for them); the loop of
 * --compare takes the controller's number of cables, `cables` (at most MAX_CABLES), so it
 * runs the FMUs packed for any robot (`cdpr pack --scenario`). */
enum { AXES = 6, CABLES = 8, MAX_CABLES = 64 };
static const char *axes[AXES] = {"x", "y", "z", "phi", "theta", "psi"};
static int cables = CABLES;

typedef struct {
    const char *prefix; /* CSV column prefix */
    int n;              /* columns */
} Group;

/* Column order of one output row (must match row_values below); the tension group's size is
 * set to `cables` when the FMUs are loaded. */
static Group groups[] = {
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
    else if (strcmp(groups[g].prefix, "tension") == 0)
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
/* --cables: wire the cable sensors instead of the pose. */
static int cables_mode = 0;

/* The plant's encoder noise with --cables (tests/data/paper-cable-lengths.toml). */
static const struct {
    const char *name;
    double value;
} ENCODERS[4] = {{"noise_cable_length_resolution", 0.0},
                 {"noise_std_cable_length", 2e-6},
                 {"noise_cable_speed_resolution", 0.0},
                 {"noise_std_cable_speed", 1e-4}};

static void compare(const double *rows, int nrows, const Table *native, double tol) {
    int stride = ncols();
    if (native->nrows < nrows) {
        fail("the native series has %d rows, the master %d", native->nrows, nrows);
        return;
    }
    int col = 0;
    for (int g = 0; g < NGROUPS; g++) {
        int idx[MAX_CABLES];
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
        int skipped = cables_mode && strncmp(groups[g].prefix, "pose", 4) == 0 &&
                      strstr(groups[g].prefix, "_meas") != NULL;
        int ok = skipped || diff <= tol * size;
        printf("  %-14s max |difference| %.3e  (size %.4g, %s)\n", groups[g].prefix, diff,
               size, skipped ? "not compared: --cables" : ok ? "ok" : "TOO LARGE");
        if (!ok) fail("%s differs from the native loop by %.3e > %.1e * %.4g", groups[g].prefix,
                      diff, tol, size);
        col += groups[g].n;
    }
}

/* ---- --timing: any step sequence (docs/fmu.md, "Off-grid communication points") --------
 * The step sequences of tests/fmpy/test_timing.py, here with no Python in the process:
 * every FMU stepped by 1 ms, 0.5 ms, 2.5 ms, irregular steps 0.3/0.7/1.0/1.5 ms repeating, a
 * stop time off the grid (the last step 0.5 ms) and an input event split at 10.5 ms,
 * 100.5 ms, ...; at every communication point the controller's sample_time must be exactly
 * k * 1e-3 and sample_count k + 1 (k = the last grid point at or before t), and the loop must
 * track. Then: the controller stepped at 0.5 ms with the plant and the reference at 1 ms equals
 * the 1 ms loop bit for bit at every grid point; all three at 0.5 ms equal the 1 ms loop to
 * 1e-9 before the first disturbance pulse (noise off); the plant (constant tensions, noise
 * off) with every sequence equals a plant stepped at 0.1 ms, the reference its closed form;
 * and the invalid-parameter cases (statuses and what the instance does afterwards). */
enum { NSCHED = 6 };
static const char *schedules[NSCHED] = {"1ms", "0.5ms", "2.5ms", "irregular", "stop-off-grid",
                                        "event-split"};
static const double TE = 1e-3;
static const double IRREGULAR[4] = {0.3e-3, 0.7e-3, 1.0e-3, 1.5e-3};

/* The communication steps covering `duration` with the named pattern (malloc'ed, *n of them). */
static double *schedule(const char *name, double duration, long *n) {
    long m = lround(duration / TE), k = 0;
    double *h = malloc(sizeof(double) * (size_t)(4 * m + 8));
    if (strcmp(name, "1ms") == 0)
        for (long i = 0; i < m; i++) h[k++] = TE;
    else if (strcmp(name, "0.5ms") == 0)
        for (long i = 0; i < lround(duration / (0.5 * TE)); i++) h[k++] = 0.5 * TE;
    else if (strcmp(name, "2.5ms") == 0)
        for (long i = 0; i < lround(duration / (2.5 * TE)); i++) h[k++] = 2.5 * TE;
    else if (strcmp(name, "irregular") == 0)
        for (long i = 0; i < lround(duration / 3.5e-3); i++)
            for (int j = 0; j < 4; j++) h[k++] = IRREGULAR[j];
    else if (strcmp(name, "stop-off-grid") == 0) {
        for (long i = 0; i < m; i++) h[k++] = TE;
        h[k++] = 0.5 * TE;
    } else if (strcmp(name, "event-split") == 0)
        for (long i = 0; i < m; i++) {
            if (i % 90 == 10) {
                h[k++] = 0.5 * TE;
                h[k++] = 0.5 * TE;
            } else
                h[k++] = TE;
        }
    *n = k;
    return h;
}

/* A fresh instance of f (the previous one, if any, freed). */
static int fresh(Fmu *f) {
    if (f->c) f->freeInstance(f->c);
    f->c = f->instantiate(f->name, fmi2CoSimulation, f->guid, f->uri, &callbacks, 0, log_all);
    if (!f->c) fail("%s: fmi2Instantiate failed", f->name);
    return f->c != NULL;
}

static void set1(Fmu *f, const char *name, double v) {
    fmi2ValueReference vr = vr_of(f, name);
    if (f->v3)
        check((fmi2Status)f->setFloat64(f->c, &vr, 1, &v, 1), f, name);
    else
        check(f->setReal(f->c, &vr, 1, &v), f, name);
}

static void set_integer(Fmu *f, const char *name, int v) {
    fmi2ValueReference vr = vr_of(f, name);
    int32_t v32 = v;
    fmi2Integer v2 = v;
    if (f->v3)
        check((fmi2Status)f->setInt32(f->c, &vr, 1, &v32, 1), f, name);
    else
        check(f->setInteger(f->c, &vr, 1, &v2), f, name);
}

/* ---- the loop's ports: a group of Real values of one FMU, FMI 2.0 or 3.0 ---------------- */
typedef struct {
    Fmu *f;
    fmi2ValueReference vr[MAX_CABLES];
    size_t nvr, n;
} Port;

/* group[1..n] (FMI 2.0, and the FMI 3.0 scalars of a mixed-unit vector such as pose), or the
 * FMI 3.0 array `group` of n values. */
static void port(Port *p, Fmu *f, const char *group, int n) {
    p->f = f;
    p->n = (size_t)n;
    if (f->v3 && variable_tag(f, group)) {
        p->vr[0] = vr_of(f, group);
        p->nvr = 1;
    } else {
        vrs_of(f, group, n, p->vr);
        p->nvr = (size_t)n;
    }
}

static void get_port(const Port *p, double *out) {
    Fmu *f = p->f;
    if (f->v3)
        check((fmi2Status)f->getFloat64(f->c, p->vr, p->nvr, out, p->n), f, "fmi3GetFloat64");
    else
        check(f->getReal(f->c, p->vr, p->n, out), f, "fmi2GetReal");
}

static void set_port(const Port *p, const double *v) {
    Fmu *f = p->f;
    if (f->v3)
        check((fmi2Status)f->setFloat64(f->c, p->vr, p->nvr, v, p->n), f, "fmi3SetFloat64");
    else
        check(f->setReal(f->c, p->vr, p->n, v), f, "fmi2SetReal");
}

/* Initialization Mode, entered (FMI 2.0 after fmi2SetupExperiment) and left; with event mode
 * an FMI 3.0 instance is then in Event Mode. */
static void init_begin(Fmu *f) {
    if (f->v3) {
        check((fmi2Status)f->enterInitializationMode3(f->c, false, 0.0, 0.0, false, 0.0), f,
              "fmi3EnterInitializationMode");
        return;
    }
    check(f->setupExperiment(f->c, 0, 0.0, 0.0, 0, 0.0), f, "fmi2SetupExperiment");
    check(f->enterInitializationMode(f->c), f, "fmi2EnterInitializationMode");
}

static void init_end(Fmu *f) {
    if (f->v3) {
        check((fmi2Status)f->exitInitializationMode3(f->c), f, "fmi3ExitInitializationMode");
        f->in_event = f->event_mode;
        return;
    }
    check(f->exitInitializationMode(f->c), f, "fmi2ExitInitializationMode");
}

/* Event mode (FMI 3.0 Co-Simulation, --event-mode): at a communication point where the last
 * step ended on an event, enter Event Mode (before the inputs are set)... */
static void event_enter(Fmu *f) {
    if (f->event_mode && f->pending && !f->in_event) {
        check((fmi2Status)f->enterEventMode3(f->c), f, "fmi3EnterEventMode");
        f->in_event = 1;
    }
    f->pending = 0;
}

/* ... and, the inputs set, update the discrete states (the controller's sample) until done. */
static void event_update(Fmu *f) {
    if (!f->in_event) return;
    bool need = true, terminate = false, nominals = false, values = false, defined = false;
    double next = 0.0;
    for (int i = 0; need && i < 100 && !failures; i++)
        check((fmi2Status)f->updateDiscreteStates3(f->c, &need, &terminate, &nominals, &values,
                                                   &defined, &next),
              f, "fmi3UpdateDiscreteStates");
    if (need) fail("%s: discrete states still to update after 100 fmi3UpdateDiscreteStates", f->name);
    if (terminate) fail("%s: fmi3UpdateDiscreteStates asked to terminate", f->name);
}

/* One communication step (Step Mode entered first when in Event Mode). */
static void step(Fmu *f, double t, double h) {
    if (!f->v3) {
        check(f->doStep(f->c, t, h, 1), f, "fmi2DoStep");
        return;
    }
    if (f->in_event) {
        check((fmi2Status)f->enterStepMode3(f->c), f, "fmi3EnterStepMode");
        f->in_event = 0;
    }
    bool event = false, terminate = false, early = false;
    double last = t;
    check((fmi2Status)f->doStep3(f->c, t, h, true, &event, &terminate, &early, &last), f,
          "fmi3DoStep");
    if (early || terminate)
        fail("%s: fmi3DoStep(%g, %g) returned early (%d) or asked to terminate (%d)", f->name, t,
             h, (int)early, (int)terminate);
    f->pending = event;
}

static double get1(Fmu *f, const char *name) {
    fmi2ValueReference vr = vr_of(f, name);
    double v = NAN;
    check(f->getReal(f->c, &vr, 1, &v), f, name);
    return v;
}

static void get_group(Fmu *f, const char *group, int n, double *out) {
    fmi2ValueReference vr[MAX_CABLES];
    vrs_of(f, group, n, vr);
    check(f->getReal(f->c, vr, (size_t)n, out), f, group);
}

static void set_group(Fmu *f, const char *group, int n, const double *v) {
    fmi2ValueReference vr[MAX_CABLES];
    vrs_of(f, group, n, vr);
    check(f->setReal(f->c, vr, (size_t)n, v), f, group);
}

static void noise_off(Fmu *plant) {
    char name[64];
    for (int j = 1; j <= AXES; j++) {
        snprintf(name, sizeof name, "noise_std_pose[%d]", j);
        set1(plant, name, 0.0);
        snprintf(name, sizeof name, "noise_std_pose_dot[%d]", j);
        set1(plant, name, 0.0);
    }
}

/* fmi2SetupExperiment, fmi2EnterInitializationMode, fmi2ExitInitializationMode. */
static void initialize(Fmu *f) {
    check(f->setupExperiment(f->c, 0, 0.0, 0.0, 0, 0.0), f, "fmi2SetupExperiment");
    check(f->enterInitializationMode(f->c), f, "fmi2EnterInitializationMode");
    check(f->exitInitializationMode(f->c), f, "fmi2ExitInitializationMode");
}

/* One closed-loop run: per communication point the time, pose, reference pose, tension. */
typedef struct {
    long n;
    double *time, *pose, *ref, *tension;
} Run;

static void free_run(Run *r) {
    free(r->time);
    free(r->pose);
    free(r->ref);
    free(r->tension);
}

/* The loop of docs/fmu.md with fresh instances. `steps` (n of them) are the plant's and the
 * reference's communication steps; the controller is stepped by the same steps, or, with
 * `ctrl_halves`, by two steps of h/2 each (its inputs set again at the midpoint, from the
 * outputs held there). sample_time / sample_count are checked at every point the controller
 * is at; returns the number of mismatches. */
static long run_loop(Fmu *plant, Fmu *ctrl, Fmu *ref, const double *steps, long n, int quiet,
                     int ctrl_halves, Run *out) {
    static const char *rgroups[3] = {"pose_ref", "pose_dot_ref", "pose_ddot_ref"};
    long mismatches = 0;
    memset(out, 0, sizeof *out);
    if (!fresh(plant) || !fresh(ctrl) || !fresh(ref)) return 1;
    if (quiet) noise_off(plant);
    initialize(plant);
    initialize(ctrl);
    initialize(ref);
    fmi2ValueReference vr_time = vr_of(ctrl, "sample_time"), vr_count = vr_of(ctrl, "sample_count");
    out->time = malloc(sizeof(double) * (size_t)(n + 1));
    out->pose = malloc(sizeof(double) * AXES * (size_t)(n + 1));
    out->ref = malloc(sizeof(double) * AXES * (size_t)(n + 1));
    out->tension = malloc(sizeof(double) * CABLES * (size_t)(n + 1));
    double t = 0.0;
    for (long i = 0; i <= n && !failures; i++) {
        double r[4][AXES], meas[AXES], dmeas[AXES], tension[CABLES];
        for (int g = 0; g < 3; g++) get_group(ref, rgroups[g], AXES, r[g]);
        get_group(ref, "wrench_ext", AXES, r[3]);
        get_group(plant, "pose_meas", AXES, meas);
        get_group(plant, "pose_dot_meas", AXES, dmeas);
        int halves = ctrl_halves && i < n ? 2 : 1;
        for (int half = 0; half < halves; half++) {
            double tc = half ? t + 0.5 * steps[i] : t;
            set_group(ctrl, "pose_meas", AXES, meas);
            set_group(ctrl, "pose_dot_meas", AXES, dmeas);
            for (int g = 0; g < 3; g++) set_group(ctrl, rgroups[g], AXES, r[g]);
            double tc_tension[CABLES];
            get_group(ctrl, "tension", CABLES, half ? tc_tension : tension);
            /* the sample the outputs come from: the last grid point at or before tc */
            long k = (long)floor(tc / TE + 1e-6);
            double st = NAN;
            fmi2Integer sc = -1;
            check(ctrl->getReal(ctrl->c, &vr_time, 1, &st), ctrl, "fmi2GetReal(sample_time)");
            check(ctrl->getInteger(ctrl->c, &vr_count, 1, &sc), ctrl, "fmi2GetInteger(sample_count)");
            if (st != (double)k * TE || sc != k + 1) {
                if (mismatches++ < 5)
                    fail("at t = %.17g: sample_time %.17g, sample_count %d; want %.17g, %ld", tc,
                         st, (int)sc, (double)k * TE, k + 1);
            }
            if (half && memcmp(tc_tension, tension, sizeof tension) != 0 && mismatches++ < 5)
                fail("at t = %.17g (between grid points) the tension changed", tc);
            if (i == n) break;
            if (halves == 2) check(ctrl->doStep(ctrl->c, tc, 0.5 * steps[i], 1), ctrl, "fmi2DoStep");
        }
        out->time[i] = t;
        get_group(plant, "pose", AXES, out->pose + AXES * i);
        memcpy(out->ref + AXES * i, r[0], sizeof r[0]);
        memcpy(out->tension + CABLES * i, tension, sizeof tension);
        out->n = i + 1;
        if (i == n) break;
        set_group(plant, "tension", CABLES, tension);
        set_group(plant, "wrench_ext", AXES, r[3]);
        check(ref->doStep(ref->c, t, steps[i], 1), ref, "fmi2DoStep");
        if (halves == 1) check(ctrl->doStep(ctrl->c, t, steps[i], 1), ctrl, "fmi2DoStep");
        check(plant->doStep(plant->c, t, steps[i], 1), plant, "fmi2DoStep");
        t += steps[i];
    }
    return mismatches;
}

typedef struct {
    double rms_pos, max_pos, max_rot;
} Tracking;

/* RMS and largest |e_pos| (m), largest |e_rot| component (rad) after the first 0.2 s. */
static Tracking tracking(const Run *r) {
    Tracking tr = {0, 0, 0};
    long m = 0;
    double sum = 0.0;
    for (long i = 0; i < r->n; i++) {
        if (r->time[i] < 0.2) continue;
        double e2 = 0.0;
        for (int j = 0; j < AXES; j++) {
            double e = fabs(r->pose[AXES * i + j] - r->ref[AXES * i + j]);
            if (j < 3) {
                e2 += e * e;
                if (e > tr.max_pos || e != e) tr.max_pos = e;
            } else if (e > tr.max_rot || e != e)
                tr.max_rot = e;
        }
        sum += e2;
        m++;
    }
    tr.rms_pos = m ? sqrt(sum / (double)m) : NAN;
    return tr;
}

static int all_finite(const double *v, long n) {
    for (long i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* The plant (noise off, constant tensions) and the reference alone with `steps`: the plant
 * against a plant stepped at 0.1 ms at the common instants, the reference's x against its
 * closed form 1.5 sin(2 pi t / 10). */
static void plant_and_reference(Fmu *plant, Fmu *ref, const char *name, const double *steps,
                                long n) {
    static const double tensions[CABLES] = {5100, 4900, 5050, 4950, 5000, 5000, 5020, 4980};
    Fmu fine = *plant;
    fine.c = NULL;
    fine.name = "plant-fine";
    if (!fresh(plant) || !fresh(&fine) || !fresh(ref)) return;
    noise_off(plant);
    noise_off(&fine);
    initialize(plant);
    initialize(&fine);
    initialize(ref);
    set_group(plant, "tension", CABLES, tensions);
    set_group(&fine, "tension", CABLES, tensions);
    double t = 0.0, tf = 0.0, worst_plant = 0.0, worst_ref = 0.0;
    long nfine = 0;
    for (long i = 0; i < n && !failures; i++) {
        double x = get1(ref, "pose_ref[1]");
        double e = fabs(x - 1.5 * sin(2.0 * 3.14159265358979323846 * t / 10.0));
        if (e > worst_ref || e != e) worst_ref = e;
        check(plant->doStep(plant->c, t, steps[i], 1), plant, "fmi2DoStep");
        check(ref->doStep(ref->c, t, steps[i], 1), ref, "fmi2DoStep");
        t += steps[i];
        for (; nfine < lround(t / 1e-4); nfine++, tf += 1e-4)
            check(fine.doStep(fine.c, tf, 1e-4, 1), &fine, "fmi2DoStep");
        double a[AXES], b[AXES];
        get_group(plant, "pose", AXES, a);
        get_group(&fine, "pose", AXES, b);
        for (int j = 0; j < AXES; j++) {
            double d = fabs(a[j] - b[j]);
            if (d > worst_plant || d != d) worst_plant = d;
        }
    }
    fine.freeInstance(fine.c);
    int ok = worst_plant < 1e-9 && worst_ref < 1e-12;
    printf("  %-14s plant vs 0.1 ms plant %.3e m, reference vs closed form %.3e m, %ld steps  %s\n",
           name, worst_plant, worst_ref, n, ok ? "ok" : "TOO LARGE");
    if (!ok) fail("%s: plant %.3e (limit 1e-9), reference %.3e (limit 1e-12)", name, worst_plant,
                  worst_ref);
}

/* ---- invalid parameters and refused calls (docs/fmu.md, "Errors") ------------------------ */
static int cases_failed = 0;

/* A call's status is `want` and, when `needle`, the log since the call names it. */
static void expect(const char *what, fmi2Status got, fmi2Status want, const char *needle) {
    int ok = got == want && (!needle || strstr(logged, needle));
    printf("  %-62s status %d (want %d)%s%s%s  %s\n", what, (int)got, (int)want,
           needle ? ", log \"" : "", needle ? needle : "", needle ? "\"" : "", ok ? "ok" : "WRONG");
    if (!ok) {
        cases_failed++;
        fflush(stdout);
        fprintf(stderr, "master: %s: status %d, want %d; log:\n%s", what, (int)got, (int)want, logged);
    }
    clear_log();
}

static void expect_true(const char *what, int cond) {
    printf("  %-62s %s\n", what, cond ? "ok" : "WRONG");
    if (!cond) cases_failed++;
}

static void invalid_cases(Fmu *plant, Fmu *ctrl) {
    fmi2ValueReference te = vr_of(ctrl, "sample_period"), tmax = vr_of(ctrl, "tension_max"),
                       tension1 = vr_of(ctrl, "tension[1]"), law = vr_of(ctrl, "law"),
                       meas1 = vr_of(ctrl, "pose_meas[1]"), count = vr_of(ctrl, "sample_count"),
                       alpha1 = vr_of(ctrl, "alpha[1]"), mass = vr_of(plant, "mass");
    fmi2ValueReference ptension[CABLES];
    vrs_of(plant, "tension", CABLES, ptension);
    double v, before, after;
    fmi2Integer iv;
    expecting = 1;
    clear_log();

    /* 1. sample_period < 0: set accepted (finite), refused at fmi2ExitInitializationMode; the
     * instance is in the error state (no step) until fmi2Reset, then works */
    if (!fresh(ctrl)) return;
    v = -1e-3;
    expect("controller sample_period = -1e-3: fmi2SetReal", ctrl->setReal(ctrl->c, &te, 1, &v),
           fmi2OK, NULL);
    check(ctrl->setupExperiment(ctrl->c, 0, 0.0, 0.0, 0, 0.0), ctrl, "fmi2SetupExperiment");
    expect("  fmi2EnterInitializationMode", ctrl->enterInitializationMode(ctrl->c), fmi2OK, NULL);
    expect("  fmi2ExitInitializationMode", ctrl->exitInitializationMode(ctrl->c), fmi2Error,
           "sample_period: must be finite and >= ");
    expect("  fmi2DoStep in the error state", ctrl->doStep(ctrl->c, 0.0, 1e-3, 1), fmi2Error,
           "not allowed in state Error");
    expect("  fmi2Reset", ctrl->reset(ctrl->c), fmi2OK, NULL);
    v = 1e-3;
    check(ctrl->setReal(ctrl->c, &te, 1, &v), ctrl, "fmi2SetReal");
    initialize(ctrl);
    expect("  after fmi2Reset, sample_period = 1e-3: fmi2DoStep",
           ctrl->doStep(ctrl->c, 0.0, 1e-3, 1), fmi2OK, NULL);

    /* 2. tension_max < tension_min: refused at the first read of a computed value */
    if (!fresh(ctrl)) return;
    v = 5.0;
    expect("controller tension_max = 5 < tension_min = 10: fmi2SetReal",
           ctrl->setReal(ctrl->c, &tmax, 1, &v), fmi2OK, NULL);
    check(ctrl->setupExperiment(ctrl->c, 0, 0.0, 0.0, 0, 0.0), ctrl, "fmi2SetupExperiment");
    check(ctrl->enterInitializationMode(ctrl->c), ctrl, "fmi2EnterInitializationMode");
    expect("  fmi2GetReal(tension[1]) in initialization mode",
           ctrl->getReal(ctrl->c, &tension1, 1, &v), fmi2Error, "tension_max: must be > tension_min");
    expect("  fmi2ExitInitializationMode in the error state", ctrl->exitInitializationMode(ctrl->c),
           fmi2Error, NULL);

    /* 3. refused values change nothing and leave the instance usable: parameters before
     * initialization (fixed parameters cannot be set afterwards), then an input and steps */
    if (!fresh(ctrl)) return;
    v = NAN;
    expect("controller sample_period = NaN: fmi2SetReal", ctrl->setReal(ctrl->c, &te, 1, &v),
           fmi2Error, "is not finite; nothing was set");
    iv = 7;
    expect("controller law = 7: fmi2SetInteger", ctrl->setInteger(ctrl->c, &law, 1, &iv), fmi2Error,
           "law = 7 is not a valid code");
    initialize(ctrl);
    check(ctrl->getInteger(ctrl->c, &law, 1, &iv), ctrl, "fmi2GetInteger");
    check(ctrl->getReal(ctrl->c, &te, 1, &v), ctrl, "fmi2GetReal");
    expect_true("  initialized: law still 1, sample_period still 1e-3", iv == 1 && v == 1e-3);
    check(ctrl->getReal(ctrl->c, &tension1, 1, &before), ctrl, "fmi2GetReal");
    v = NAN;
    expect("controller pose_meas[1] = NaN: fmi2SetReal", ctrl->setReal(ctrl->c, &meas1, 1, &v),
           fmi2Error, "is not finite; nothing was set");
    check(ctrl->getReal(ctrl->c, &tension1, 1, &after), ctrl, "fmi2GetReal");
    expect_true("  tension[1] unchanged", after == before);
    v = NAN;
    expect("controller fmi2DoStep(0, NaN)", ctrl->doStep(ctrl->c, 0.0, v, 1), fmi2Error,
           "communicationStepSize must be finite and > 0");
    expect("controller fmi2DoStep(0, -1e-3)", ctrl->doStep(ctrl->c, 0.0, -1e-3, 1), fmi2Error,
           "communicationStepSize must be finite and > 0");
    expect("  then fmi2DoStep(0, 1e-3)", ctrl->doStep(ctrl->c, 0.0, 1e-3, 1), fmi2OK, NULL);
    check(ctrl->getInteger(ctrl->c, &count, 1, &iv), ctrl, "fmi2GetInteger");
    expect_true("  sample_count 2", iv == 2);

    /* 4. a step of more than 10^5 samples is refused and changes nothing */
    if (!fresh(ctrl)) return;
    v = 1e-6;
    check(ctrl->setReal(ctrl->c, &te, 1, &v), ctrl, "fmi2SetReal");
    initialize(ctrl);
    check(ctrl->getReal(ctrl->c, &alpha1, 1, &before), ctrl, "fmi2GetReal");
    expect("controller sample_period 1e-6: fmi2DoStep(0, 10) (1e7 samples)",
           ctrl->doStep(ctrl->c, 0.0, 10.0, 1), fmi2Error, "at most 100000");
    check(ctrl->getReal(ctrl->c, &alpha1, 1, &after), ctrl, "fmi2GetReal");
    expect_true("  alpha[1] unchanged", after == before);
    expect("  then fmi2DoStep(0, 1e-3) (1000 samples)", ctrl->doStep(ctrl->c, 0.0, 1e-3, 1), fmi2OK,
           NULL);
    check(ctrl->getInteger(ctrl->c, &count, 1, &iv), ctrl, "fmi2GetInteger");
    expect_true("  sample_count 1001", iv == 1001);

    /* 5. the plant: mass < 0 refused at fmi2ExitInitializationMode; a negative tension refused
     * by fmi2SetReal with nothing of the array set */
    if (!fresh(plant)) return;
    v = -1.0;
    expect("plant mass = -1: fmi2SetReal", plant->setReal(plant->c, &mass, 1, &v), fmi2OK, NULL);
    check(plant->setupExperiment(plant->c, 0, 0.0, 0.0, 0, 0.0), plant, "fmi2SetupExperiment");
    check(plant->enterInitializationMode(plant->c), plant, "fmi2EnterInitializationMode");
    expect("  fmi2ExitInitializationMode", plant->exitInitializationMode(plant->c), fmi2Error,
           "mass: must be > 0 kg");
    if (!fresh(plant)) return;
    initialize(plant);
    double t8[CABLES] = {5000, 5000, 5000, -1, 5000, 5000, 5000, 5000}, got[CABLES];
    expect("plant tension[4] = -1: fmi2SetReal(tension[1..8])",
           plant->setReal(plant->c, ptension, CABLES, t8), fmi2Error,
           "tension[4] = -1.0 is below its minimum 0.0: a cable can only pull");
    check(plant->getReal(plant->c, ptension, CABLES, got), plant, "fmi2GetReal");
    expect_true("  tension[1] not set (still 0)", got[0] == 0.0);
    expect("  then fmi2DoStep(0, 1e-3)", plant->doStep(plant->c, 0.0, 1e-3, 1), fmi2OK, NULL);
    expecting = 0;
    if (cases_failed) fail("%d invalid-parameter checks failed", cases_failed);
}

static int timing(Fmu *plant, Fmu *ctrl, Fmu *ref, double duration) {
    printf("master (" PLATFORM ") --timing: step sequences over %g s (docs/fmu.md, \"Off-grid "
           "communication points\")\n", duration);
    Run runs[NSCHED];
    Tracking tr[NSCHED];
    memset(runs, 0, sizeof runs);
    for (int s = 0; s < NSCHED && !failures; s++) {
        long n;
        double *steps = schedule(schedules[s], duration, &n);
        long bad = run_loop(plant, ctrl, ref, steps, n, 0, 0, &runs[s]);
        tr[s] = tracking(&runs[s]);
        int finite = all_finite(runs[s].tension, CABLES * runs[s].n);
        int tracks = s == 2 ? tr[s].max_pos < 0.05 && tr[s].max_rot < 0.1
                            : tr[s].max_pos < 3.0 * tr[0].max_pos + 1e-4 &&
                                  tr[s].max_rot < 3.0 * tr[0].max_rot + 1e-4;
        double end = runs[s].time[runs[s].n - 1];
        int end_ok = strcmp(schedules[s], "stop-off-grid") != 0 || fabs(end - (duration + 0.5e-3)) < 1e-12;
        printf("  %-14s %6ld points, end %.6f s: RMS |e_pos| %.3f mm, max axis |e_pos| %.3f mm, "
               "max |e_rot| %.3f mrad; sample_time/count %s  %s\n",
               schedules[s], runs[s].n, end, tr[s].rms_pos * 1e3, tr[s].max_pos * 1e3,
               tr[s].max_rot * 1e3, bad ? "WRONG" : "exact at every point",
               tracks && finite && end_ok && !bad ? "ok" : "FAILED");
        if (!tracks || !finite || !end_ok) fail("%s: the loop does not track (or ends at %.17g)", schedules[s], end);
        free(steps);
    }

    /* the controller at 0.5 ms, the plant and the reference at 1 ms: the 1 ms loop bit for bit */
    if (!failures) {
        long n;
        double *steps = schedule("1ms", duration, &n);
        Run half;
        long bad = run_loop(plant, ctrl, ref, steps, n, 0, 1, &half);
        long diff = 0;
        for (long i = 0; i < half.n && i < runs[0].n; i++)
            diff += memcmp(half.pose + AXES * i, runs[0].pose + AXES * i, sizeof(double) * AXES) != 0 ||
                    memcmp(half.tension + CABLES * i, runs[0].tension + CABLES * i,
                           sizeof(double) * CABLES) != 0;
        printf("  controller at 0.5 ms, plant and reference at 1 ms: %ld of %ld grid points differ "
               "from the 1 ms loop (bit for bit); sample_time/count %s  %s\n",
               diff, half.n, bad ? "WRONG" : "exact", diff || bad || half.n != runs[0].n ? "FAILED" : "ok");
        if (diff || half.n != runs[0].n) fail("the 0.5 ms controller differs from the 1 ms loop");
        free_run(&half);
        free(steps);
    }

    /* all three at 0.5 ms, noise off, before the first pulse (t < 0.3 s): equal to rounding */
    if (!failures) {
        double quiet = duration < 0.3 ? duration : 0.3;
        long n1, n2;
        double *s1 = schedule("1ms", quiet, &n1), *s2 = schedule("0.5ms", quiet, &n2);
        Run a, b;
        run_loop(plant, ctrl, ref, s1, n1, 1, 0, &a);
        run_loop(plant, ctrl, ref, s2, n2, 1, 0, &b);
        double d = 0.0;
        for (long i = 0; i < a.n && 2 * i < b.n; i++)
            for (int j = 0; j < AXES; j++) {
                double e = fabs(b.pose[AXES * 2 * i + j] - a.pose[AXES * i + j]);
                if (e > d || e != e) d = e;
            }
        int ok = d < 1e-9 && 2 * (a.n - 1) == b.n - 1;
        printf("  all three at 0.5 ms vs 1 ms, noise off, t < %g s: max |pose difference| %.3e  %s\n",
               quiet, d, ok ? "ok" : "TOO LARGE");
        if (!ok) fail("0.5 ms vs 1 ms (no disturbance yet): %.3e", d);
        free_run(&a);
        free_run(&b);
        free(s1);
        free(s2);
    }
    for (int s = 0; s < NSCHED; s++) free_run(&runs[s]);

    /* the plant and the reference alone, every sequence */
    printf("plant and reference alone (noise off, constant tensions):\n");
    for (int s = 0; s < NSCHED && !failures; s++) {
        long n;
        double *steps = schedule(schedules[s], duration < 0.35 ? duration : 0.35, &n);
        plant_and_reference(plant, ref, schedules[s], steps, n);
        free(steps);
    }

    printf("invalid parameters and refused calls (docs/fmu.md, \"Errors\"):\n");
    if (!failures) invalid_cases(plant, ctrl);
    return failures == 0;
}

/* ---- main ------------------------------------------------------------------------------ */
static void usage(void) {
    fprintf(stderr, "usage: master [--duration T] [--step H] [--law N] [--seed N] [--out FILE] "
                    "[--compare FILE] [--tol TOL] [--log] [--keep-loaded] [--timing] [--cables] [--event-mode] PLANT_DIR "
                    "CONTROLLER_DIR REFERENCE_DIR\n");
}

int main(int argc, char **argv) {
    double duration = -1.0, te = 1e-3, tol = 1e-9;
    int law = 1, timing_mode = 0, seed = -1;
    const char *out = NULL, *native_csv = NULL, *dirs[3];
    int ndirs = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has = i + 1 < argc;
        if (strcmp(a, "--duration") == 0 && has) duration = atof(argv[++i]);
        else if (strcmp(a, "--step") == 0 && has) te = atof(argv[++i]);
        else if (strcmp(a, "--law") == 0 && has) law = atoi(argv[++i]);
        else if (strcmp(a, "--seed") == 0 && has) seed = atoi(argv[++i]);
        else if (strcmp(a, "--out") == 0 && has) out = argv[++i];
        else if (strcmp(a, "--compare") == 0 && has) native_csv = argv[++i];
        else if (strcmp(a, "--tol") == 0 && has) tol = atof(argv[++i]);
        else if (strcmp(a, "--log") == 0) log_all = 1;
        else if (strcmp(a, "--keep-loaded") == 0) keep_loaded = 1;
        else if (strcmp(a, "--timing") == 0) timing_mode = 1;
        else if (strcmp(a, "--cables") == 0) cables_mode = 1;
        else if (strcmp(a, "--event-mode") == 0) event_mode_wanted = 1;
        else if (a[0] != '-' && ndirs < 3) dirs[ndirs++] = a;
        else {
            usage();
            return 2;
        }
    }
    if (duration < 0) duration = timing_mode ? 2.0 : 10.0;
    if (ndirs != 3 || !(te > 0) || !(duration >= 0)) {
        usage();
        return 2;
    }

    Fmu plant, ctrl, ref;
    int loaded = load(&plant, "plant", dirs[0]) & load(&ctrl, "controller", dirs[1]) &
                 load(&ref, "reference", dirs[2]);
    if (loaded) {
        /* the number of cables: the controller's tension[1..m] (FMI 3.0: the start of the
         * structural parameter `cables`, the size of the array tension) */
        char name[64];
        cables = 0;
        const char *tag = ctrl.v3 ? variable_tag(&ctrl, "cables") : NULL;
        if (tag && attribute(tag, "start", name, sizeof name)) cables = atoi(name);
        for (; !ctrl.v3;) {
            snprintf(name, sizeof name, "name=\"tension[%d]\"", cables + 1);
            if (!strstr(ctrl.xml, name) || cables == MAX_CABLES) break;
            cables++;
        }
        snprintf(name, sizeof name, "name=\"tension[%d]\"", cables);
        const char *ptag = plant.v3 ? variable_tag(&plant, "cables") : NULL;
        char pc[16] = "";
        int plant_has = plant.v3 ? (ptag && attribute(ptag, "start", pc, sizeof pc) && atoi(pc) == cables)
                                 : strstr(plant.xml, name) != NULL;
        if (cables < 1 || cables > MAX_CABLES || !plant_has) {
            fail("the controller has %d cables (tension[1..%d]) and the plant does not", cables,
                 cables);
            loaded = 0;
        }
        for (int g = 0; g < NGROUPS; g++)
            if (strcmp(groups[g].prefix, "tension") == 0) groups[g].n = cables;
        if (timing_mode && (plant.v3 || ctrl.v3 || ref.v3)) {
            fail("--timing is written for the FMI 2.0 FMUs");
            loaded = 0;
        }
        if (timing_mode && cables != CABLES) {
            fail("--timing is written for the paper FMUs (%d cables), not %d", CABLES, cables);
            loaded = 0;
        }
    }
    if (timing_mode) {
        int ok = loaded && timing(&plant, &ctrl, &ref, duration);
        unload(&plant);
        unload(&ctrl);
        unload(&ref);
        if (!ok || failures) {
            fprintf(stderr, "master: FAILED (%d errors)\n", failures);
            return 1;
        }
        printf("master: ok\n");
        return 0;
    }
    long n = lround(duration / te);
    int stride = ncols();
    double *rows = NULL;
    long k = 0;
    if (loaded) {
        /* the loop's ports, by name */
        Port p_meas, p_dmeas, p_pose, p_dot, p_tension, p_wext;
        Port c_meas, c_dmeas, c_ref[3], c_tension, c_wrench, c_sigma, c_alpha;
        Port r_out[4];
        static const char *ref_groups[3] = {"pose_ref", "pose_dot_ref", "pose_ddot_ref"};
        port(&p_meas, &plant, "pose_meas", AXES);
        port(&p_dmeas, &plant, "pose_dot_meas", AXES);
        port(&p_pose, &plant, "pose", AXES);
        port(&p_dot, &plant, "pose_dot", AXES);
        port(&p_tension, &plant, "tension", cables);
        port(&p_wext, &plant, "wrench_ext", AXES);
        port(&c_meas, &ctrl, "pose_meas", AXES);
        port(&c_dmeas, &ctrl, "pose_dot_meas", AXES);
        Port p_len, p_spd, c_len, c_spd;
        if (cables_mode) {
            port(&p_len, &plant, "cable_length_meas", cables);
            port(&p_spd, &plant, "cable_speed_meas", cables);
            port(&c_len, &ctrl, "cable_length_meas", cables);
            port(&c_spd, &ctrl, "cable_speed_meas", cables);
        }
        /* a plant with drives: winch speeds to the controller, motor torques back */
        int drives = variable_tag(&plant, "motor_torque[1]") || variable_tag(&plant, "motor_torque");
        Port p_wspeed, c_wspeed, p_torque, c_torque;
        if (drives) {
            printf("master: a plant with drives (motor_torque inputs): winch_speed and "
                   "motor_torque wired too\n");
            port(&p_wspeed, &plant, "winch_speed", cables);
            port(&c_wspeed, &ctrl, "winch_speed", cables);
            port(&c_torque, &ctrl, "motor_torque", cables);
            port(&p_torque, &plant, "motor_torque", cables);
        }
        for (int g = 0; g < 3; g++) {
            port(&c_ref[g], &ctrl, ref_groups[g], AXES);
            port(&r_out[g], &ref, ref_groups[g], AXES);
        }
        port(&r_out[3], &ref, "wrench_ext", AXES);
        port(&c_tension, &ctrl, "tension", cables);
        port(&c_wrench, &ctrl, "wrench", AXES);
        port(&c_sigma, &ctrl, "sigma", AXES);
        port(&c_alpha, &ctrl, "alpha", AXES);

        /* initialization: plant and reference with their defaults, the controller with
         * law and sample_period = the communication step */
        Fmu *all[3] = {&plant, &ctrl, &ref};
        for (int i = 0; i < 3 && !failures; i++) {
            if (all[i] == &plant && cables_mode)
                for (int e = 0; e < 4; e++) set1(&plant, ENCODERS[e].name, ENCODERS[e].value);
            if (all[i] == &ctrl && cables_mode) set_integer(&ctrl, "measurement", 2);
            if (all[i] == &plant && seed >= 0) set_integer(&plant, "noise_seed", seed);
            if (all[i] == &ctrl) {
                set_integer(&ctrl, "law", law);
                set1(&ctrl, "sample_period", te);
            }
            init_begin(all[i]);
            init_end(all[i]);
        }

        rows = malloc(sizeof(double) * (size_t)(n + 1) * (size_t)stride);
        for (k = 0; k <= n && !failures; k++) {
            double t = (double)k * te;
            double r[4][AXES], meas[AXES], dmeas[AXES], tension[MAX_CABLES], torque[MAX_CABLES];
            double *row = rows + (size_t)k * (size_t)stride;
            /* 1. reference outputs, plant measurements */
            for (int g = 0; g < 4; g++) get_port(&r_out[g], r[g]);
            get_port(&p_meas, meas);
            get_port(&p_dmeas, dmeas);
            /* 2. controller inputs (in Event Mode at a sample, with --event-mode), then its
             * tension */
            event_enter(&ctrl);
            if (cables_mode) {
                double len[MAX_CABLES], spd[MAX_CABLES];
                get_port(&p_len, len);
                get_port(&p_spd, spd);
                set_port(&c_len, len);
                set_port(&c_spd, spd);
            } else {
                set_port(&c_meas, meas);
                set_port(&c_dmeas, dmeas);
            }
            for (int g = 0; g < 3; g++) set_port(&c_ref[g], r[g]);
            if (drives) {
                double wspeed[MAX_CABLES];
                get_port(&p_wspeed, wspeed);
                set_port(&c_wspeed, wspeed);
            }
            event_update(&ctrl);
            get_port(&c_tension, tension);
            if (drives) get_port(&c_torque, torque);
            /* the row: time, pose, pose_dot, pose_meas, pose_dot_meas, ref, wrench, sigma,
             * alpha, tension, wrench_ext */
            double *v = row;
            *v++ = t;
            get_port(&p_pose, v), v += AXES;
            get_port(&p_dot, v), v += AXES;
            memcpy(v, meas, sizeof meas), v += AXES;
            memcpy(v, dmeas, sizeof dmeas), v += AXES;
            memcpy(v, r[0], sizeof r[0]), v += AXES;
            get_port(&c_wrench, v), v += AXES;
            get_port(&c_sigma, v), v += AXES;
            get_port(&c_alpha, v), v += AXES;
            memcpy(v, tension, sizeof(double) * (size_t)cables), v += cables;
            memcpy(v, r[3], sizeof r[3]);
            if (k == n) break;
            /* 3. plant inputs */
            set_port(&p_tension, tension);
            set_port(&p_wext, r[3]);
            if (drives) set_port(&p_torque, torque);
            /* 4. step all three */
            step(&ref, t, te);
            step(&ctrl, t, te);
            step(&plant, t, te);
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
