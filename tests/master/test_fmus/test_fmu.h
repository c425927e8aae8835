/* A minimal FMI 2.0 co-simulation framework for the master's test FMUs: test_fmu.c implements
 * every fmi2 function once (state machine, GUID check, resource URI, logging); a model supplies
 * only its TestModel table. These FMUs exist to test the importer and are not shipped. */
#ifndef DUALCAP_TEST_FMU_H
#define DUALCAP_TEST_FMU_H

#include "fmi2_test_api.h"

typedef struct TestInstance TestInstance;

typedef struct {
  const char* guid;
  size_t model_size; /* bytes of the model's own state, zeroed then set_defaults */
  void (*set_defaults)(void* model);
  /* Optional hooks; NULL means nothing to do. */
  fmi2Status (*instantiated)(TestInstance* instance, void* model);
  fmi2Status (*exit_initialization)(TestInstance* instance, void* model);
  /* Access by value reference; return fmi2Error for an unknown one. NULL: no such type. */
  fmi2Status (*get_real)(TestInstance*, void* model, fmi2ValueReference, fmi2Real*);
  fmi2Status (*get_integer)(TestInstance*, void* model, fmi2ValueReference, fmi2Integer*);
  fmi2Status (*get_boolean)(TestInstance*, void* model, fmi2ValueReference, fmi2Boolean*);
  fmi2Status (*get_string)(TestInstance*, void* model, fmi2ValueReference, fmi2String*);
  fmi2Status (*set_real)(TestInstance*, void* model, fmi2ValueReference, fmi2Real);
  fmi2Status (*set_integer)(TestInstance*, void* model, fmi2ValueReference, fmi2Integer);
  fmi2Status (*set_boolean)(TestInstance*, void* model, fmi2ValueReference, fmi2Boolean);
  fmi2Status (*set_string)(TestInstance*, void* model, fmi2ValueReference, fmi2String);
  /* Advance from t by h. *reached is the time the model got to (t + h unless it discards). */
  fmi2Status (*do_step)(TestInstance*, void* model, fmi2Real t, fmi2Real h, fmi2Real* reached);
} TestModel;

extern const TestModel test_model; /* defined by each model */

/* Services for the models. */
void test_log(TestInstance* instance, fmi2Status status, const char* category, const char* format, ...)
    __attribute__((format(printf, 4, 5)));
const char* test_resource_directory(const TestInstance* instance); /* decoded, no trailing '/' */
int test_in_initialization(const TestInstance* instance);

#endif
