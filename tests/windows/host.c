/* A small FMI 2.0 and FMI 3.0 Co-Simulation master for Windows, run under wine by
 * tests/windows.rs.
 *
 * It loads binaries/win64/Parachute.dll with LoadLibrary, as a Windows importer does, and
 * drives it through the standard's C functions only:
 *   - every Table 1 canopy from line stretch to t = 10 s at h = 0.05 s, printing each step's
 *     values with 17 significant digits (the test compares them with the Linux binary);
 *   - a bad parameter (canopy 17): fmi2Error with a message through the variadic logger, then
 *     fmi2Reset and a good run;
 *   - an FMU state round trip (get at t = 1, step, set, step again: the same values);
 *   - the same DLL's fmi3 functions (it is also the FMI 3.0 FMU's binary): every canopy again
 *     (the Enumeration through fmi3SetInt64), printed as "row3" lines that the test compares
 *     with the fmi2 rows bit for bit, and a bad canopy with fmi3Reset after it.
 *
 * Usage: host.exe DLL GUID VR_canopy VR_V VR_x VR_F_D VR_F_max VR_t_O VR_x_steady
 * (the value references come from the test, which takes them from modelDescription.xml).
 * Exit code 0 only if every call behaved as the standard says.
 */
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <windows.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal, 5 Pending */
typedef void (*fmi2Logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    fmi2Logger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *,
                                     const fmi2CallbackFunctions *, int, int);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetupExperiment)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*Simple)(fmi2Component);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, int);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, double *);
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const int *);
typedef fmi2Status (*GetState)(fmi2Component, void **);
typedef fmi2Status (*SetState)(fmi2Component, void *);
typedef fmi2Status (*FreeState)(fmi2Component, void **);

static char last_message[1024];
static fmi2Status last_status = -1;

/* The standard's logger is variadic: the FMU sends the format "%s" and its text. */
static void logger(void *env, const char *name, fmi2Status status, const char *category,
                   const char *message, ...) {
    va_list ap;
    (void)env;
    (void)name;
    (void)category;
    va_start(ap, message);
    vsnprintf(last_message, sizeof last_message, message, ap);
    va_end(ap);
    last_status = status;
}

/* fmi3LogMessageCallback: no format, the message itself. */
static void logger3(void *env, int status, const char *category, const char *message) {
    (void)env;
    (void)category;
    snprintf(last_message, sizeof last_message, "%s", message);
    last_status = status;
}

typedef void *(*Instantiate3)(const char *, const char *, const char *, bool, bool, bool, bool,
                              const unsigned int *, size_t, void *,
                              void (*)(void *, int, const char *, const char *), void *);
typedef int (*EnterInit3)(void *, bool, double, double, bool, double);
typedef int (*DoStep3)(void *, double, double, bool, bool *, bool *, bool *, double *);
typedef int (*GetFloat64)(void *, const unsigned int *, size_t, double *, size_t);
typedef int (*SetInt64)(void *, const unsigned int *, size_t, const int64_t *, size_t);

static HMODULE dll;
static void *get(const char *name) {
    void *f = (void *)GetProcAddress(dll, name);
    if (!f) {
        fprintf(stderr, "missing export %s\n", name);
        exit(2);
    }
    return f;
}

#define CHECK(call, want)                                                                 \
    do {                                                                                  \
        fmi2Status s_ = (call);                                                           \
        if (s_ != (want)) {                                                               \
            fprintf(stderr, "line %d: %s returned %d, expected %d (last log: %s)\n",      \
                    __LINE__, #call, s_, want, last_message);                             \
            exit(1);                                                                      \
        }                                                                                 \
    } while (0)

int main(int argc, char **argv) {
    if (argc != 10) {
        fprintf(stderr, "usage: %s DLL GUID VR_canopy VR_V VR_x VR_F_D VR_F_max VR_t_O VR_x_steady\n",
                argv[0]);
        return 2;
    }
    dll = LoadLibraryA(argv[1]);
    if (!dll) {
        fprintf(stderr, "LoadLibrary(%s) failed: %lu\n", argv[1], GetLastError());
        return 2;
    }
    const char *guid = argv[2];
    fmi2ValueReference vr_canopy = (fmi2ValueReference)atoi(argv[3]);
    fmi2ValueReference out[6];
    for (int i = 0; i < 6; i++) out[i] = (fmi2ValueReference)atoi(argv[4 + i]);

    Instantiate instantiate = (Instantiate)get("fmi2Instantiate");
    FreeInstance free_instance = (FreeInstance)get("fmi2FreeInstance");
    SetupExperiment setup = (SetupExperiment)get("fmi2SetupExperiment");
    Simple enter_init = (Simple)get("fmi2EnterInitializationMode");
    Simple exit_init = (Simple)get("fmi2ExitInitializationMode");
    Simple terminate = (Simple)get("fmi2Terminate");
    Simple reset = (Simple)get("fmi2Reset");
    DoStep do_step = (DoStep)get("fmi2DoStep");
    GetReal get_real = (GetReal)get("fmi2GetReal");
    SetInteger set_integer = (SetInteger)get("fmi2SetInteger");
    GetState get_state = (GetState)get("fmi2GetFMUstate");
    SetState set_state = (SetState)get("fmi2SetFMUstate");
    FreeState free_state = (FreeState)get("fmi2FreeFMUstate");
    const char *version = ((const char *(*)(void))get("fmi2GetVersion"))();
    printf("version %s\n", version);

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    const double h = 0.05;
    double v[6];

    for (int canopy = 1; canopy <= 16; canopy++) {
        fmi2Component c = instantiate("win", 1, guid, "", &cb, 0, 0);
        if (!c) {
            fprintf(stderr, "fmi2Instantiate failed: %s\n", last_message);
            return 1;
        }
        CHECK(set_integer(c, &vr_canopy, 1, &canopy), 0);
        CHECK(setup(c, 0, 0.0, 0.0, 0, 0.0), 0);
        CHECK(enter_init(c), 0);
        CHECK(exit_init(c), 0);
        for (int k = 0; k < 200; k++) {
            CHECK(do_step(c, k * h, h, 1), 0);
            CHECK(get_real(c, out, 6, v), 0);
            printf("row %d %d %.17g %.17g %.17g %.17g %.17g %.17g\n", canopy, k + 1, v[0], v[1],
                   v[2], v[3], v[4], v[5]);
        }
        CHECK(terminate(c), 0);
        free_instance(c);
    }

    /* bad input: fmi2Error and a message; fmi2Reset makes the instance usable again */
    fmi2Component c = instantiate("win", 1, guid, "", &cb, 0, 0);
    int bad = 17, good = 5;
    CHECK(set_integer(c, &vr_canopy, 1, &bad), 3);
    if (last_status != 3 || !strstr(last_message, "canopy")) {
        fprintf(stderr, "no error message for canopy 17: %d %s\n", last_status, last_message);
        return 1;
    }
    printf("error %s\n", last_message);
    CHECK(reset(c), 0);
    CHECK(set_integer(c, &vr_canopy, 1, &good), 0);
    CHECK(setup(c, 0, 0.0, 0.0, 0, 0.0), 0);
    CHECK(enter_init(c), 0);
    CHECK(exit_init(c), 0);

    /* FMU state: the same continuation twice */
    double t = 0.0, first[6], again[6];
    for (; t < 1.0 - 1e-12; t += h) CHECK(do_step(c, t, h, 1), 0);
    void *state = NULL;
    CHECK(get_state(c, &state), 0);
    CHECK(do_step(c, t, 1.0, 1), 0);
    CHECK(get_real(c, out, 6, first), 0);
    CHECK(set_state(c, state), 0);
    CHECK(do_step(c, t, 1.0, 1), 0);
    CHECK(get_real(c, out, 6, again), 0);
    if (memcmp(first, again, sizeof first) != 0) {
        fprintf(stderr, "FMU state round trip differs\n");
        return 1;
    }
    CHECK(free_state(c, &state), 0);
    printf("state ok %.17g %.17g\n", first[0], first[1]);
    CHECK(terminate(c), 0);
    free_instance(c);

    /* the same model through the fmi3 functions */
    Instantiate3 instantiate3 = (Instantiate3)get("fmi3InstantiateCoSimulation");
    void (*free3)(void *) = (void (*)(void *))get("fmi3FreeInstance");
    EnterInit3 enter_init3 = (EnterInit3)get("fmi3EnterInitializationMode");
    Simple exit_init3 = (Simple)get("fmi3ExitInitializationMode");
    Simple reset3 = (Simple)get("fmi3Reset");
    DoStep3 do_step3 = (DoStep3)get("fmi3DoStep");
    GetFloat64 get_float64 = (GetFloat64)get("fmi3GetFloat64");
    SetInt64 set_int64 = (SetInt64)get("fmi3SetInt64");
    printf("version3 %s\n", ((const char *(*)(void))get("fmi3GetVersion"))());
    for (int canopy = 1; canopy <= 16; canopy++) {
        void *c3 = instantiate3("win3", guid, "", false, false, false, false, NULL, 0, NULL,
                                logger3, NULL);
        if (!c3) {
            fprintf(stderr, "fmi3InstantiateCoSimulation failed: %s\n", last_message);
            return 1;
        }
        int64_t which = canopy;
        CHECK(set_int64(c3, &vr_canopy, 1, &which, 1), 0);
        CHECK(enter_init3(c3, false, 0.0, 0.0, false, 0.0), 0);
        CHECK(exit_init3(c3), 0);
        for (int k = 0; k < 200; k++) {
            bool event = true, stop = true, early = true;
            double last = -1.0;
            CHECK(do_step3(c3, k * h, h, true, &event, &stop, &early, &last), 0);
            if (event || stop || early || last != k * h + h) {
                fprintf(stderr, "fmi3DoStep flags %d %d %d, last %g\n", event, stop, early, last);
                return 1;
            }
            CHECK(get_float64(c3, out, 6, v, 6), 0);
            printf("row3 %d %d %.17g %.17g %.17g %.17g %.17g %.17g\n", canopy, k + 1, v[0],
                   v[1], v[2], v[3], v[4], v[5]);
        }
        free3(c3);
    }
    /* bad input: fmi3Error and a message; fmi3Reset makes the instance usable again */
    void *c3 = instantiate3("win3", guid, "", false, false, false, false, NULL, 0, NULL, logger3,
                            NULL);
    int64_t bad3 = 17, good3 = 5;
    CHECK(set_int64(c3, &vr_canopy, 1, &bad3, 1), 3);
    printf("error3 %s\n", last_message);
    CHECK(reset3(c3), 0);
    CHECK(set_int64(c3, &vr_canopy, 1, &good3, 1), 0);
    CHECK(enter_init3(c3, false, 0.0, 0.0, false, 0.0), 0);
    CHECK(exit_init3(c3), 0);
    free3(c3);
    FreeLibrary(dll);
    printf("done\n");
    return 0;
}
