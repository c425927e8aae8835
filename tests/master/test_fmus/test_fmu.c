/* Every fmi2 function of a co-simulation FMU, written once for the test models. The state
 * machine is strict on purpose: a master that calls out of order, or passes a communication
 * point that does not continue the previous step, gets fmi2Error and a message saying why. */
#include "test_fmu.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

typedef enum { kInstantiated, kInitialization, kStepping, kStepFailed, kTerminated, kFailed } State;

struct TestInstance {
  fmi2CallbackFunctions callbacks;
  char name[128];
  char resources[4096];
  int logging_on;
  State state;
  fmi2Real time;
  void* model;
};

void test_log(TestInstance* instance, fmi2Status status, const char* category, const char* format, ...) {
  if (status == fmi2OK && !instance->logging_on) return;
  char message[1024];
  va_list arguments;
  va_start(arguments, format);
  vsnprintf(message, sizeof message, format, arguments);
  va_end(arguments);
  instance->callbacks.logger(instance->callbacks.componentEnvironment, instance->name, status, category, "%s",
                             message);
}

const char* test_resource_directory(const TestInstance* instance) { return instance->resources; }

int test_in_initialization(const TestInstance* instance) { return instance->state == kInitialization; }

static int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/* file:///abs, file://localhost/abs and file:/abs, percent-decoded (FMI 2.0.5 section 2.1.5). */
static int decode_file_uri(const char* uri, char* out, size_t size) {
  const char* p = NULL;
  if (strncmp(uri, "file:///", 8) == 0) p = uri + 7;
  else if (strncmp(uri, "file://localhost/", 17) == 0) p = uri + 16;
  else if (strncmp(uri, "file:/", 6) == 0) p = uri + 5;
  if (p == NULL) return 0;
  size_t n = 0;
  for (; *p != '\0'; ++p) {
    char c = *p;
    if (c == '%') {
      const int hi = hex_value(p[1]);
      const int lo = hi < 0 ? -1 : hex_value(p[2]);
      if (lo < 0) return 0;
      c = (char)(hi * 16 + lo);
      p += 2;
    }
    if (n + 1 >= size) return 0;
    out[n++] = c;
  }
  while (n > 1 && out[n - 1] == '/') --n;
  out[n] = '\0';
  return 1;
}

static fmi2Status illegal(TestInstance* instance, const char* function) {
  test_log(instance, fmi2Error, "logStatusError", "%s: illegal call sequence", function);
  instance->state = kFailed;
  return fmi2Error;
}

#define REQUIRE(instance, condition, function) \
  do {                                         \
    if ((instance) == NULL) return fmi2Error;  \
    if (!(condition)) return illegal((instance), (function)); \
  } while (0)

/* ---- common API */

FMI2_EXPORT const char* fmi2GetTypesPlatform(void) { return "default"; }
FMI2_EXPORT const char* fmi2GetVersion(void) { return "2.0"; }

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String categories[]) {
  (void)n;
  (void)categories;
  TestInstance* instance = (TestInstance*)c;
  if (instance == NULL) return fmi2Error;
  instance->logging_on = on;
  return fmi2OK;
}

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                                          const fmi2CallbackFunctions* callbacks, fmi2Boolean visible,
                                          fmi2Boolean logging_on) {
  (void)visible;
  if (callbacks == NULL || callbacks->logger == NULL || callbacks->allocateMemory == NULL ||
      callbacks->freeMemory == NULL) {
    return NULL;
  }
  if (name == NULL || type != fmi2CoSimulation) {
    callbacks->logger(callbacks->componentEnvironment, name, fmi2Error, "logStatusError",
                      "fmi2Instantiate: a co-simulation instance with a name is required (type %d)", (int)type);
    return NULL;
  }
  if (guid == NULL || strcmp(guid, test_model.guid) != 0) {
    /* A real format with arguments: the importer's logger must format it itself. */
    callbacks->logger(callbacks->componentEnvironment, name, fmi2Error, "logStatusError",
                      "GUID mismatch: the binary is %s, the modelDescription.xml says %s", test_model.guid,
                      guid ? guid : "(null)");
    return NULL;
  }
  TestInstance* instance = (TestInstance*)callbacks->allocateMemory(1, sizeof(TestInstance));
  if (instance == NULL) return NULL;
  instance->callbacks = *callbacks;
  snprintf(instance->name, sizeof instance->name, "%s", name);
  instance->logging_on = logging_on;
  instance->state = kInstantiated;
  if (resources == NULL || !decode_file_uri(resources, instance->resources, sizeof instance->resources)) {
    test_log(instance, fmi2Error, "logStatusError", "fmi2Instantiate: cannot use fmuResourceLocation \"%s\"",
             resources ? resources : "(null)");
    callbacks->freeMemory(instance);
    return NULL;
  }
  instance->model = callbacks->allocateMemory(1, test_model.model_size);
  if (instance->model == NULL) {
    callbacks->freeMemory(instance);
    return NULL;
  }
  test_model.set_defaults(instance->model);
  if (test_model.instantiated != NULL && test_model.instantiated(instance, instance->model) > fmi2Warning) {
    callbacks->freeMemory(instance->model);
    callbacks->freeMemory(instance);
    return NULL;
  }
  test_log(instance, fmi2OK, "logEvents", "instantiated with resources at %s", instance->resources);
  return instance;
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) {
  TestInstance* instance = (TestInstance*)c;
  if (instance == NULL) return;
  fmi2CallbackFreeMemory free_memory = instance->callbacks.freeMemory;
  free_memory(instance->model);
  free_memory(instance);
}

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance,
                                           fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop) {
  (void)tolerance_defined;
  (void)tolerance;
  (void)stop_defined;
  (void)stop;
  TestInstance* instance = (TestInstance*)c;
  REQUIRE(instance, instance->state == kInstantiated, "fmi2SetupExperiment");
  instance->time = start;
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  TestInstance* instance = (TestInstance*)c;
  REQUIRE(instance, instance->state == kInstantiated, "fmi2EnterInitializationMode");
  instance->state = kInitialization;
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  TestInstance* instance = (TestInstance*)c;
  REQUIRE(instance, instance->state == kInitialization, "fmi2ExitInitializationMode");
  fmi2Status status = fmi2OK;
  if (test_model.exit_initialization != NULL) status = test_model.exit_initialization(instance, instance->model);
  instance->state = status > fmi2Warning ? kFailed : kStepping;
  return status;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
  TestInstance* instance = (TestInstance*)c;
  REQUIRE(instance, instance->state == kStepping || instance->state == kStepFailed, "fmi2Terminate");
  instance->state = kTerminated;
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  TestInstance* instance = (TestInstance*)c;
  if (instance == NULL) return fmi2Error;
  memset(instance->model, 0, test_model.model_size);
  test_model.set_defaults(instance->model);
  instance->state = kInstantiated;
  instance->time = 0.0;
  return fmi2OK;
}

#define ACCESS(kind, value_type, hook)                                                          \
  TestInstance* instance = (TestInstance*)c;                                                             \
  REQUIRE(instance, instance->state != kTerminated && instance->state != kFailed, kind);                 \
  if (n > 0 && (vr == NULL || value == NULL)) return illegal(instance, kind);                            \
  if (test_model.hook == NULL) {                                                                         \
    test_log(instance, fmi2Error, "logStatusError", "%s: the model has no " value_type " variables", kind); \
    return fmi2Error;                                                                                    \
  }                                                                                                      \
  for (size_t i = 0; i < n; ++i) {                                                                       \
    const fmi2Status status = test_model.hook(instance, instance->model, vr[i], ACCESS_ARG);             \
    if (status > fmi2Warning) {                                                                          \
      test_log(instance, status, "logStatusError", "%s: value reference %u rejected", kind, vr[i]);      \
      return status;                                                                                     \
    }                                                                                                    \
  }                                                                                                      \
  return fmi2OK

#define ACCESS_ARG &value[i]
FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
  ACCESS("fmi2GetReal", "Real", get_real);
}
FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
  ACCESS("fmi2GetInteger", "Integer", get_integer);
}
FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
  ACCESS("fmi2GetBoolean", "Boolean", get_boolean);
}
FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
  ACCESS("fmi2GetString", "String", get_string);
}
#undef ACCESS_ARG
#define ACCESS_ARG value[i]
FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
  ACCESS("fmi2SetReal", "Real", set_real);
}
FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                      const fmi2Integer value[]) {
  ACCESS("fmi2SetInteger", "Integer", set_integer);
}
FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                      const fmi2Boolean value[]) {
  ACCESS("fmi2SetBoolean", "Boolean", set_boolean);
}
FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                     const fmi2String value[]) {
  ACCESS("fmi2SetString", "String", set_string);
}
#undef ACCESS_ARG

static fmi2Status unsupported(fmi2Component c, const char* function) {
  TestInstance* instance = (TestInstance*)c;
  if (instance != NULL) test_log(instance, fmi2Error, "logStatusError", "%s is not supported", function);
  return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) {
  (void)s;
  return unsupported(c, "fmi2GetFMUstate");
}
FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
  (void)s;
  return unsupported(c, "fmi2SetFMUstate");
}
FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) {
  (void)s;
  return unsupported(c, "fmi2FreeFMUstate");
}
FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* size) {
  (void)s;
  (void)size;
  return unsupported(c, "fmi2SerializedFMUstateSize");
}
FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size) {
  (void)s;
  (void)bytes;
  (void)size;
  return unsupported(c, "fmi2SerializeFMUstate");
}
FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size,
                                               fmi2FMUstate* s) {
  (void)bytes;
  (void)size;
  (void)s;
  return unsupported(c, "fmi2DeSerializeFMUstate");
}
FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                                    const fmi2ValueReference k[], size_t nk, const fmi2Real dk[],
                                                    fmi2Real du[]) {
  (void)u;
  (void)nu;
  (void)k;
  (void)nk;
  (void)dk;
  (void)du;
  return unsupported(c, "fmi2GetDirectionalDerivative");
}

/* ---- co-simulation API */

FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                                   const fmi2Integer order[], const fmi2Real value[]) {
  (void)vr;
  (void)n;
  (void)order;
  (void)value;
  return unsupported(c, "fmi2SetRealInputDerivatives");
}
FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                                    const fmi2Integer order[], fmi2Real value[]) {
  (void)vr;
  (void)n;
  (void)order;
  (void)value;
  return unsupported(c, "fmi2GetRealOutputDerivatives");
}

#ifndef TEST_FMU_OMIT_DO_STEP
FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_set_prior) {
  (void)no_set_prior;
  TestInstance* instance = (TestInstance*)c;
  REQUIRE(instance, instance->state == kStepping, "fmi2DoStep");
  /* A master must continue where the last step ended (t_n + h_n = t_{n+1} up to rounding). */
  if (fabs(t - instance->time) > 1e-12 * fmax(1.0, fabs(t))) {
    test_log(instance, fmi2Error, "logStatusError",
             "fmi2DoStep: currentCommunicationPoint %.17g does not continue from the FMU time %.17g", t,
             instance->time);
    instance->state = kFailed;
    return fmi2Error;
  }
  if (!(h > 0.0)) {
    test_log(instance, fmi2Error, "logStatusError", "fmi2DoStep: communicationStepSize %.17g is not > 0", h);
    instance->state = kFailed;
    return fmi2Error;
  }
  fmi2Real reached = t + h;
  const fmi2Status status = test_model.do_step(instance, instance->model, t, h, &reached);
  instance->time = reached;
  if (status == fmi2Discard) instance->state = kStepFailed;
  else if (status > fmi2Discard) instance->state = kFailed;
  return status;
}
#endif

FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported(c, "fmi2CancelStep"); }

FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Status* value) {
  (void)kind;
  (void)value;
  return unsupported(c, "fmi2GetStatus");
}
FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real* value) {
  TestInstance* instance = (TestInstance*)c;
  if (instance == NULL || value == NULL || kind != fmi2LastSuccessfulTime) return unsupported(c, "fmi2GetRealStatus");
  *value = instance->time;
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Integer* value) {
  (void)kind;
  (void)value;
  return unsupported(c, "fmi2GetIntegerStatus");
}
FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean* value) {
  if (c == NULL || value == NULL || kind != fmi2Terminated) return unsupported(c, "fmi2GetBooleanStatus");
  *value = fmi2False;
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind kind, fmi2String* value) {
  (void)kind;
  (void)value;
  return unsupported(c, "fmi2GetStringStatus");
}
