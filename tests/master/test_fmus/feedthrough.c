/* Input -> output for every FMI type (Real, Integer, Boolean, String, Enumeration). The inputs
 * set before a step are held over it and appear at the outputs at its end (zero-order hold);
 * in initialization mode the outputs follow the inputs at once. real_out = real_in +
 * real_offset. resource_text is the first line of resources/greeting.txt, read at instantiation
 * through fmuResourceLocation. */
#include "test_fmu.h"

#include <stdio.h>
#include <string.h>

enum { kRealIn = 0, kRealOut = 1, kRealOffset = 2 };                 /* Real */
enum { kIntIn = 0, kIntOut = 1, kEnumIn = 2, kEnumOut = 3 };         /* Integer (and Enumeration) */
enum { kBoolIn = 0, kBoolOut = 1 };                                  /* Boolean */
enum { kStringIn = 0, kStringOut = 1, kResourceText = 2 };           /* String */

#define TEXT_SIZE 256

typedef struct {
  fmi2Real real_in, real_out, real_offset;
  fmi2Integer int_in, int_out, enum_in, enum_out;
  fmi2Boolean bool_in, bool_out;
  char string_in[TEXT_SIZE], string_out[TEXT_SIZE], resource_text[TEXT_SIZE];
} Feedthrough;

static void update_outputs(Feedthrough* f) {
  f->real_out = f->real_in + f->real_offset;
  f->int_out = f->int_in;
  f->enum_out = f->enum_in;
  f->bool_out = f->bool_in;
  memcpy(f->string_out, f->string_in, TEXT_SIZE);
}

static void set_defaults(void* m) {
  Feedthrough* f = (Feedthrough*)m;
  f->enum_in = 1;
  update_outputs(f);
}

static fmi2Status instantiated(TestInstance* instance, void* m) {
  Feedthrough* f = (Feedthrough*)m;
  char path[4200];
  snprintf(path, sizeof path, "%s/greeting.txt", test_resource_directory(instance));
  FILE* file = fopen(path, "r");
  if (file == NULL) {
    test_log(instance, fmi2Error, "logStatusError", "cannot open the resource %s", path);
    return fmi2Error;
  }
  if (fgets(f->resource_text, TEXT_SIZE, file) == NULL) f->resource_text[0] = '\0';
  fclose(file);
  f->resource_text[strcspn(f->resource_text, "\r\n")] = '\0';
  return fmi2OK;
}

static fmi2Status exit_initialization(TestInstance* instance, void* m) {
  (void)instance;
  update_outputs((Feedthrough*)m);
  return fmi2OK;
}

static fmi2Status do_step(TestInstance* instance, void* m, fmi2Real t, fmi2Real h, fmi2Real* reached) {
  (void)instance;
  (void)t;
  (void)h;
  (void)reached;
  update_outputs((Feedthrough*)m);
  return fmi2OK;
}

static void follow_in_initialization(TestInstance* instance, Feedthrough* f) {
  if (test_in_initialization(instance)) update_outputs(f);
}

static fmi2Status get_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real* value) {
  Feedthrough* f = (Feedthrough*)m;
  follow_in_initialization(instance, f);
  switch (vr) {
    case kRealIn: *value = f->real_in; return fmi2OK;
    case kRealOut: *value = f->real_out; return fmi2OK;
    case kRealOffset: *value = f->real_offset; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status set_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real value) {
  (void)instance;
  Feedthrough* f = (Feedthrough*)m;
  switch (vr) {
    case kRealIn: f->real_in = value; return fmi2OK;
    case kRealOffset: f->real_offset = value; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status get_integer(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Integer* value) {
  Feedthrough* f = (Feedthrough*)m;
  follow_in_initialization(instance, f);
  switch (vr) {
    case kIntIn: *value = f->int_in; return fmi2OK;
    case kIntOut: *value = f->int_out; return fmi2OK;
    case kEnumIn: *value = f->enum_in; return fmi2OK;
    case kEnumOut: *value = f->enum_out; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status set_integer(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Integer value) {
  Feedthrough* f = (Feedthrough*)m;
  switch (vr) {
    case kIntIn: f->int_in = value; return fmi2OK;
    case kEnumIn:
      if (value < 1 || value > 3) {
        test_log(instance, fmi2Error, "logStatusError", "enum_in = %d is not a Color (1..3)", value);
        return fmi2Error;
      }
      f->enum_in = value;
      return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status get_boolean(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Boolean* value) {
  Feedthrough* f = (Feedthrough*)m;
  follow_in_initialization(instance, f);
  switch (vr) {
    case kBoolIn: *value = f->bool_in; return fmi2OK;
    case kBoolOut: *value = f->bool_out; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status set_boolean(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Boolean value) {
  (void)instance;
  Feedthrough* f = (Feedthrough*)m;
  if (vr != kBoolIn) return fmi2Error;
  f->bool_in = value ? fmi2True : fmi2False;
  return fmi2OK;
}

static fmi2Status get_string(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2String* value) {
  Feedthrough* f = (Feedthrough*)m;
  follow_in_initialization(instance, f);
  switch (vr) {
    case kStringIn: *value = f->string_in; return fmi2OK;
    case kStringOut: *value = f->string_out; return fmi2OK;
    case kResourceText: *value = f->resource_text; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status set_string(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2String value) {
  Feedthrough* f = (Feedthrough*)m;
  if (vr != kStringIn || value == NULL) return fmi2Error;
  if (strlen(value) >= TEXT_SIZE) {
    test_log(instance, fmi2Error, "logStatusError", "string_in longer than %d bytes", TEXT_SIZE - 1);
    return fmi2Error;
  }
  strcpy(f->string_in, value);
  return fmi2OK;
}

const TestModel test_model = {
    .guid = "{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151003}",
    .model_size = sizeof(Feedthrough),
    .set_defaults = set_defaults,
    .instantiated = instantiated,
    .exit_initialization = exit_initialization,
    .get_real = get_real,
    .get_integer = get_integer,
    .get_boolean = get_boolean,
    .get_string = get_string,
    .set_real = set_real,
    .set_integer = set_integer,
    .set_boolean = set_boolean,
    .set_string = set_string,
    .do_step = do_step,
};
