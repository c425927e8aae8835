#include "importer.hpp"

#include <dlfcn.h>
#include <tinyxml2.h>
#include <unistd.h>
#include <zip.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dualcap::test {

// ---- TempDir

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "dualcap-fmu-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

// ---- zip

void unzip(const std::filesystem::path& archive, const std::filesystem::path& into) {
  int err = 0;
  zip_t* z = zip_open(archive.c_str(), ZIP_RDONLY, &err);
  if (z == nullptr) throw std::runtime_error("cannot open " + archive.string());
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t st;
    if (zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) != 0) continue;
    const std::string name = st.name;
    if (name.find("..") != std::string::npos) throw std::runtime_error("bad entry " + name);
    const auto target = into / name;
    if (!name.empty() && name.back() == '/') {
      std::filesystem::create_directories(target);
      continue;
    }
    std::filesystem::create_directories(target.parent_path());
    zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
    if (f == nullptr) throw std::runtime_error("cannot read entry " + name);
    std::ofstream out(target, std::ios::binary);
    char buf[65536];
    zip_int64_t got = 0;
    while ((got = zip_fread(f, buf, sizeof buf)) > 0) out.write(buf, got);
    zip_fclose(f);
  }
  zip_close(z);
}

std::vector<std::string> zip_entries(const std::filesystem::path& archive) {
  int err = 0;
  zip_t* z = zip_open(archive.c_str(), ZIP_RDONLY, &err);
  if (z == nullptr) throw std::runtime_error("cannot open " + archive.string());
  std::vector<std::string> names;
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n; ++i) names.emplace_back(zip_get_name(z, static_cast<zip_uint64_t>(i), 0));
  zip_close(z);
  return names;
}

// ---- ModelDescription

namespace {

std::string attr(const tinyxml2::XMLElement* e, const char* name, const char* fallback = "") {
  const char* v = e->Attribute(name);
  return v != nullptr ? v : fallback;
}

std::optional<std::string> opt_attr(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v != nullptr ? std::optional<std::string>(v) : std::nullopt;
}

std::vector<Unknown> unknowns(const tinyxml2::XMLElement* list) {
  std::vector<Unknown> out;
  if (list == nullptr) return out;
  for (auto* u = list->FirstChildElement("Unknown"); u; u = u->NextSiblingElement("Unknown")) {
    Unknown k;
    k.index = std::stoul(attr(u, "index", "0"));
    if (const char* deps = u->Attribute("dependencies")) {
      std::vector<std::size_t> list_of;
      std::istringstream in(deps);
      std::size_t i = 0;
      while (in >> i) list_of.push_back(i);
      k.dependencies = list_of;
    }
    out.push_back(std::move(k));
  }
  return out;
}

}  // namespace

ModelDescription ModelDescription::parse(const std::filesystem::path& xml) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(xml.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error("cannot parse " + xml.string());
  }
  const auto* root = doc.FirstChildElement("fmiModelDescription");
  if (root == nullptr) throw std::runtime_error("no fmiModelDescription in " + xml.string());
  ModelDescription md;
  md.fmi_version = attr(root, "fmiVersion");
  md.model_name = attr(root, "modelName");
  md.guid = attr(root, "guid");
  md.naming_convention = attr(root, "variableNamingConvention", "flat");
  if (const auto* cs = root->FirstChildElement("CoSimulation")) {
    md.model_identifier = attr(cs, "modelIdentifier");
    for (const auto* a = cs->FirstAttribute(); a; a = a->Next()) md.cosimulation[a->Name()] = a->Value();
  }
  if (const auto* defs = root->FirstChildElement("UnitDefinitions")) {
    for (auto* u = defs->FirstChildElement("Unit"); u; u = u->NextSiblingElement("Unit")) {
      md.units.push_back(attr(u, "name"));
    }
  }
  if (const auto* cats = root->FirstChildElement("LogCategories")) {
    for (auto* c = cats->FirstChildElement("Category"); c; c = c->NextSiblingElement("Category")) {
      md.log_categories.push_back(attr(c, "name"));
    }
  }
  if (const auto* de = root->FirstChildElement("DefaultExperiment")) {
    for (const auto* a = de->FirstAttribute(); a; a = a->Next()) {
      md.default_experiment[a->Name()] = a->DoubleValue();
    }
  }
  const auto* vars = root->FirstChildElement("ModelVariables");
  std::size_t index = 0;
  for (auto* sv = vars ? vars->FirstChildElement("ScalarVariable") : nullptr; sv;
       sv = sv->NextSiblingElement("ScalarVariable")) {
    ScalarVariable v;
    v.index = ++index;
    v.name = attr(sv, "name");
    v.vr = static_cast<fmi2ValueReference>(std::stoul(attr(sv, "valueReference", "0")));
    v.causality = attr(sv, "causality", "local");
    v.variability = attr(sv, "variability", "continuous");
    v.initial = attr(sv, "initial");
    v.description = attr(sv, "description");
    const auto* t = sv->FirstChildElement();
    if (t == nullptr) throw std::runtime_error("variable without type: " + v.name);
    v.type = t->Name();
    v.unit = attr(t, "unit");
    v.start = opt_attr(t, "start");
    v.min = opt_attr(t, "min");
    v.max = opt_attr(t, "max");
    md.variables.push_back(std::move(v));
  }
  if (const auto* ms = root->FirstChildElement("ModelStructure")) {
    const auto* outs = ms->FirstChildElement("Outputs");
    const auto* init = ms->FirstChildElement("InitialUnknowns");
    md.has_outputs_element = outs != nullptr;
    md.has_initial_unknowns_element = init != nullptr;
    md.outputs = unknowns(outs);
    md.initial_unknowns = unknowns(init);
  }
  return md;
}

const ScalarVariable& ModelDescription::var(const std::string& name) const {
  for (const auto& v : variables) {
    if (v.name == name) return v;
  }
  throw std::out_of_range("no variable " + name + " in " + model_name);
}

std::vector<const ScalarVariable*> ModelDescription::with_causality(const std::string& causality) const {
  std::vector<const ScalarVariable*> out;
  for (const auto& v : variables) {
    if (v.causality == causality) out.push_back(&v);
  }
  return out;
}

// ---- Fmi2Library

const std::vector<std::string>& Fmi2Library::function_names() {
  static const std::vector<std::string> names{
      "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
      "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
      "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
      "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
      "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
      "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
      "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
      "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus",
      "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus"};
  return names;
}

namespace {

template <class F>
F* resolve(void* handle, const char* name) {
  void* sym = dlsym(handle, name);
  if (sym == nullptr) throw std::runtime_error(std::string("missing symbol ") + name);
  return reinterpret_cast<F*>(sym);
}

}  // namespace

Fmi2Library::Fmi2Library(const std::filesystem::path& so) {
  handle_ = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) throw std::runtime_error(std::string("dlopen: ") + dlerror());
#define DUALCAP_RESOLVE(f) f = resolve<fmi2##f##TYPE>(handle_, "fmi2" #f)
  DUALCAP_RESOLVE(GetTypesPlatform);
  DUALCAP_RESOLVE(GetVersion);
  DUALCAP_RESOLVE(SetDebugLogging);
  DUALCAP_RESOLVE(Instantiate);
  DUALCAP_RESOLVE(FreeInstance);
  DUALCAP_RESOLVE(SetupExperiment);
  DUALCAP_RESOLVE(EnterInitializationMode);
  DUALCAP_RESOLVE(ExitInitializationMode);
  DUALCAP_RESOLVE(Terminate);
  DUALCAP_RESOLVE(Reset);
  DUALCAP_RESOLVE(GetReal);
  DUALCAP_RESOLVE(GetInteger);
  DUALCAP_RESOLVE(GetBoolean);
  DUALCAP_RESOLVE(GetString);
  DUALCAP_RESOLVE(SetReal);
  DUALCAP_RESOLVE(SetInteger);
  DUALCAP_RESOLVE(SetBoolean);
  DUALCAP_RESOLVE(SetString);
  DUALCAP_RESOLVE(GetFMUstate);
  DUALCAP_RESOLVE(SetFMUstate);
  DUALCAP_RESOLVE(FreeFMUstate);
  DUALCAP_RESOLVE(SerializedFMUstateSize);
  DUALCAP_RESOLVE(SerializeFMUstate);
  DUALCAP_RESOLVE(DeSerializeFMUstate);
  DUALCAP_RESOLVE(GetDirectionalDerivative);
  DUALCAP_RESOLVE(SetRealInputDerivatives);
  DUALCAP_RESOLVE(GetRealOutputDerivatives);
  DUALCAP_RESOLVE(DoStep);
  DUALCAP_RESOLVE(CancelStep);
  DUALCAP_RESOLVE(GetStatus);
  DUALCAP_RESOLVE(GetRealStatus);
  DUALCAP_RESOLVE(GetIntegerStatus);
  DUALCAP_RESOLVE(GetBooleanStatus);
  DUALCAP_RESOLVE(GetStringStatus);
#undef DUALCAP_RESOLVE
}

Fmi2Library::~Fmi2Library() {
  if (handle_ != nullptr) dlclose(handle_);
}

// ---- LoadedFmu

LoadedFmu::LoadedFmu(const std::filesystem::path& fmu) {
  unzip(fmu, dir_.path());
  md_ = ModelDescription::parse(dir_.path() / "modelDescription.xml");
  lib_ = std::make_unique<Fmi2Library>(binary());
}

std::filesystem::path LoadedFmu::binary() const {
  return dir_.path() / "binaries" / "linux64" / (md_.model_identifier + ".so");
}

std::string LoadedFmu::resource_uri() const { return "file://" + (dir_.path() / "resources").string(); }

// ---- LogCapture

void LogCapture::logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                        fmi2String category, fmi2String message, ...) {
  auto* self = static_cast<LogCapture*>(env);
  va_list args;
  va_start(args, message);
  char buf[4096];
  std::vsnprintf(buf, sizeof buf, message, args);
  va_end(args);
  if (self == nullptr) return;
  const std::lock_guard lock(self->mutex_);
  self->records_.push_back({instance ? instance : "", status, category ? category : "",
                            message ? message : "", buf});
}

std::vector<LogRecord> LogCapture::records() const {
  const std::lock_guard lock(mutex_);
  return records_;
}

bool LogCapture::contains(const std::string& text) const {
  const std::lock_guard lock(mutex_);
  for (const auto& r : records_) {
    if (r.message.find(text) != std::string::npos) return true;
  }
  return false;
}

void LogCapture::clear() {
  const std::lock_guard lock(mutex_);
  records_.clear();
}

// ---- Slave

namespace {
void* allocate(std::size_t n, std::size_t size) { return std::calloc(n, size); }
void release(void* p) { std::free(p); }
}  // namespace

Slave::Slave(const LoadedFmu& fmu, const std::string& name, LogCapture* log, bool logging_on,
             const char* guid)
    : fmu_(fmu), callbacks_{&LogCapture::logger, &allocate, &release, nullptr, log} {
  const std::string uri = fmu.resource_uri();
  c_ = fmu.lib().Instantiate(name.c_str(), fmi2CoSimulation, guid ? guid : fmu.md().guid.c_str(),
                             uri.c_str(), &callbacks_, fmi2False, logging_on ? fmi2True : fmi2False);
  if (c_ == nullptr && guid == nullptr) throw std::runtime_error("fmi2Instantiate failed");
}

Slave::~Slave() {
  if (c_ != nullptr) fmu_.lib().FreeInstance(c_);
}

fmi2Status Slave::setup(double start, std::optional<double> stop) {
  return lib().SetupExperiment(c_, fmi2False, 0.0, start, stop ? fmi2True : fmi2False, stop.value_or(0.0));
}
fmi2Status Slave::enter_init() { return lib().EnterInitializationMode(c_); }
fmi2Status Slave::exit_init() { return lib().ExitInitializationMode(c_); }

void Slave::initialize(double start) {
  if (setup(start) != fmi2OK || enter_init() != fmi2OK || exit_init() != fmi2OK) {
    throw std::runtime_error("initialization of " + md().model_name + " failed");
  }
}

fmi2Status Slave::step(double t, double h) { return lib().DoStep(c_, t, h, fmi2True); }

fmi2Status Slave::set(const std::string& name, double value) {
  const fmi2ValueReference vr = md().vr(name);
  return lib().SetReal(c_, &vr, 1, &value);
}
fmi2Status Slave::set_int(const std::string& name, int value) {
  const fmi2ValueReference vr = md().vr(name);
  return lib().SetInteger(c_, &vr, 1, &value);
}
fmi2Status Slave::set_bool(const std::string& name, bool value) {
  const fmi2ValueReference vr = md().vr(name);
  const fmi2Boolean b = value ? fmi2True : fmi2False;
  return lib().SetBoolean(c_, &vr, 1, &b);
}

double Slave::real(const std::string& name) const {
  const fmi2ValueReference vr = md().vr(name);
  fmi2Real v = 0;
  if (lib().GetReal(c_, &vr, 1, &v) != fmi2OK) throw std::runtime_error("fmi2GetReal " + name);
  return v;
}
int Slave::integer(const std::string& name) const {
  const fmi2ValueReference vr = md().vr(name);
  fmi2Integer v = 0;
  if (lib().GetInteger(c_, &vr, 1, &v) != fmi2OK) throw std::runtime_error("fmi2GetInteger " + name);
  return v;
}
bool Slave::boolean(const std::string& name) const {
  const fmi2ValueReference vr = md().vr(name);
  fmi2Boolean v = 0;
  if (lib().GetBoolean(c_, &vr, 1, &v) != fmi2OK) throw std::runtime_error("fmi2GetBoolean " + name);
  return v != fmi2False;
}

std::vector<double> Slave::outputs() const {
  std::vector<double> out;
  for (const auto* v : md().with_causality("output")) {
    if (v->type == "Real") out.push_back(real(v->name));
    else if (v->type == "Integer") out.push_back(integer(v->name));
    else if (v->type == "Boolean") out.push_back(boolean(v->name) ? 1.0 : 0.0);
  }
  return out;
}

}  // namespace dualcap::test
