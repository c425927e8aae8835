// dualcap export-cross-check DIR: the capture system's three units in the layout of the FMI
// Cross-Check (the modelica/fmi-cross-check repository), so that any importer can check itself
// against what our master computes:
//
//   DIR/fmus/2.0/cs/linux64/dualcap/<version>/<Unit>/
//     <Unit>.fmu       the unit as built
//     <Unit>_in.csv    its inputs as they arrive at its ports in Case 3
//     <Unit>_ref.csv   its outputs, computed by our master running the unit alone on _in.csv
//     <Unit>_ref.opt   StartTime, StopTime, StepSize, RelTol (and OutputIntervalLength)
//     ReadMe.md        what the files are and how to reproduce them
//
// Sample and hold: in the coupled run a unit's inputs change only at communication points, and
// a single-FMU run (ours, FMPy's) sets the inputs at the start of each step from the table,
// interpolating Reals linearly between rows. With one row per communication point t_n holding
// the value set before the step from t_n, the interpolation is evaluated at the rows themselves
// (weight 0), so the unit alone sees bit for bit what it saw in the system. One difference is
// left: alone, a unit is also initialised with the t_0 row (the first step's values), where the
// system gave it its sources' initial outputs; no output of the capture units at t_0 depends on
// that, which the comparison with the coupled run below confirms (it would show at t_0).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "arguments.hpp"
#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/algorithm/step_checks.hpp"
#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/input/input_table.hpp"
#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/master/observer/csv_writer.hpp"
#include "dualcap/master/simulation/single_fmu.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system.hpp"
#include "dualcap/master/system/system_simulation.hpp"

namespace dualcap::cli {
namespace {
// The command's own names, apart from those of the files it is batched with (unity build).
namespace cross_check {

using namespace dualcap::master;
using model::VariableType;

// The rules' limits, in the units FMPy's validator (fmpy.cross_check) counts them in.
constexpr std::uintmax_t kCsvLimit = 1024 * 1024;       // 1 MB per CSV file
constexpr std::uintmax_t kFmuLimit = 10 * 1024 * 1024;  // 10 MB per FMU

// Case 3's first impacts and the rebounds between them fit in 1.5 s; with one input row per
// millisecond the largest _in.csv (the controller's 26 inputs) stays below 1 MB.
constexpr double kDefaultStop = 1.5;
constexpr double kDefaultOutputInterval = 0.01;

constexpr std::array kExportFlags{
    Flag{"--system", "FILE", Arity::One,
         "the capture system, .ssp or .ssd (default: capture/SystemStructure.ssd beside dualcap, target capture_ssp)"},
    Flag{"--stop", "T", Arity::One, "stop time of the Case 3 run and of every unit's reference (default 1.5 s)"},
    Flag{"--step", "H", Arity::One, "communication step (default: the system's, 1 ms)"},
    Flag{"--output-interval", "H", Arity::One,
         "time between rows of the _ref.csv files, a multiple of the step (default 0.01 s)"},
    Flag{"--force", "", Arity::Switch,
         "replace the files of an existing, non-empty DIR/fmus/2.0/cs/linux64/dualcap/<version>"},
};

constexpr CommandSyntax kExportSyntax{
    "export-cross-check", "DIR", 1, 1,
    "Writes the capture system's three units in the FMI Cross-Check layout:\n"
    "DIR/fmus/2.0/cs/linux64/dualcap/<version>/<Unit>/ with <Unit>.fmu, <Unit>_in.csv (the unit's inputs\n"
    "as they arrive at its ports in Case 3, one row per communication point), <Unit>_ref.csv (its outputs\n"
    "as `dualcap simulate <Unit>.fmu --input <Unit>_in.csv` computes them), <Unit>_ref.opt and ReadMe.md.\n"
    "The system's parameter bindings must equal the units' start values (a unit runs alone on its own).\n"
    "Every CSV is kept within 1 MB and every FMU within 10 MB (the rules' limits), else nothing is\n"
    "written. An existing non-empty version folder is refused unless --force, which replaces the\n"
    "units' files (other files there are left as they are).",
    kExportFlags};

std::filesystem::path default_capture_system() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "capture/SystemStructure.ssd";
  return exe.parent_path() / "capture" / "SystemStructure.ssd";
}

std::string csv_name(std::string_view name) {
  std::string text = "\"";
  for (const char c : name) text += c == '"' ? std::string("\"\"") : std::string(1, c);
  return text + "\"";
}

// One unit's inputs, read back from its instance after each communication step: the values the
// master set before that step, whatever the coupling algorithm and the stepping order made them.
struct UnitInputs {
  std::size_t component = 0;
  std::vector<std::size_t> variables;  // model indices, in model order (the CSV's columns)
  std::vector<VariableType> types;
  std::vector<Instance::ValueReference> real_vr, integer_vr, boolean_vr;
  std::vector<std::size_t> real_column, integer_column, boolean_column;
  std::vector<std::vector<double>> rows;  // one per output point of the coupled run
};

// Observes the coupled run at every communication point: the times, the inputs of every unit and
// the recorded channels (every component output).
class PortRecorder final : public Observer {
 public:
  PortRecorder(SystemSimulation& simulation, std::vector<UnitInputs>& units) : simulation_(simulation), units_(units) {}

  void on_start(std::span<const Channel> channels) override { channels_.assign(channels.begin(), channels.end()); }
  void on_step(double time, const Sample& sample) override {
    times.push_back(time);
    outputs.emplace_back(sample.numbers.begin(), sample.numbers.end());
    for (auto& unit : units_) {
      Instance& instance = simulation_.instance(unit.component);
      std::vector<double> row(unit.variables.size());
      if (!unit.real_vr.empty()) {
        std::vector<fmi2::fmi2Real> values(unit.real_vr.size());
        instance.get_real(unit.real_vr, values);
        for (std::size_t i = 0; i < values.size(); ++i) row[unit.real_column[i]] = values[i];
      }
      if (!unit.integer_vr.empty()) {
        std::vector<fmi2::fmi2Integer> values(unit.integer_vr.size());
        instance.get_integer(unit.integer_vr, values);
        for (std::size_t i = 0; i < values.size(); ++i) row[unit.integer_column[i]] = values[i];
      }
      if (!unit.boolean_vr.empty()) {
        std::vector<fmi2::fmi2Boolean> values(unit.boolean_vr.size());
        instance.get_boolean(unit.boolean_vr, values);
        for (std::size_t i = 0; i < values.size(); ++i) {
          row[unit.boolean_column[i]] = values[i] != fmi2::fmi2False ? 1.0 : 0.0;
        }
      }
      unit.rows.push_back(std::move(row));
    }
  }
  void on_end(double /*time*/, RunEnd /*how*/) override {}

  [[nodiscard]] std::optional<std::size_t> channel(std::string_view name) const {
    for (const auto& c : channels_) {
      if (c.name == name && !c.is_string()) return c.slot;
    }
    return std::nullopt;
  }

  std::vector<double> times;
  std::vector<std::vector<double>> outputs;  // by channel slot

 private:
  SystemSimulation& simulation_;
  std::vector<UnitInputs>& units_;
  std::vector<Channel> channels_;
};

// The numbers of a single-unit run, beside the CSV text, for the comparison with the coupled run.
class RowCollector final : public Observer {
 public:
  void on_start(std::span<const Channel> channels) override { channels_.assign(channels.begin(), channels.end()); }
  void on_step(double time, const Sample& sample) override {
    times.push_back(time);
    std::vector<double> row;
    for (std::size_t c = 0; c < channels_.size(); ++c) row.push_back(channels_[c].is_string() ? 0.0 : sample.number(c));
    rows.push_back(std::move(row));
  }
  void on_end(double /*time*/, RunEnd /*how*/) override {}
  [[nodiscard]] const std::vector<Channel>& channels() const noexcept { return channels_; }

  std::vector<double> times;
  std::vector<std::vector<double>> rows;

 private:
  std::vector<Channel> channels_;
};

// A stream into memory: the CSV is the bytes `dualcap simulate --output` writes (the same
// CsvWriter), checked against the size limit before anything reaches the disk.
class MemoryStream {
 public:
  MemoryStream() : stream_(open_memstream(&data_, &size_)) {
    if (stream_ == nullptr) throw std::runtime_error("cannot open a memory stream");
  }
  ~MemoryStream() {
    if (stream_ != nullptr) std::fclose(stream_);
    std::free(data_);
  }
  MemoryStream(const MemoryStream&) = delete;
  MemoryStream& operator=(const MemoryStream&) = delete;
  [[nodiscard]] std::FILE* stream() const noexcept { return stream_; }
  [[nodiscard]] std::string text() {
    std::fflush(stream_);
    return std::string(data_, size_);
  }

 private:
  char* data_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* stream_;
};

struct Deviation {
  double value = 0.0;
  std::string variable;
  double time = 0.0;
};

// " (variable at t = time)" where the deviation is not 0.
std::string where(const Deviation& d) {
  return d.value > 0.0 || std::isnan(d.value) ? " (" + d.variable + " at t = " + format_number(d.time) + ")" : "";
}

struct UnitExport {
  std::string name;       // the model name: folder and file names
  std::string component;  // in the capture system
  std::filesystem::path fmu_file;
  std::string fmu_bytes, in_csv, ref_csv, ref_opt, readme;
  std::optional<double> tolerance;
  Deviation coupled;  // the reference against the unit's outputs in the coupled run
  std::size_t input_count = 0, output_count = 0;
};

std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream content;
  content << in.rdbuf();
  if (!in && !in.eof()) throw std::runtime_error("cannot read " + file.string());
  return content.str();
}

// A unit alone cannot be given the system's parameter bindings (the cross-check has no place for
// them): refused unless every bound value is the unit's own start value.
void require_bindings_at_start_values(const SystemComponent& component) {
  const auto& variables = component.model().variables;
  for (const auto& bound : component.start_values) {
    const auto& variable = variables[bound.variable];
    if (variable.start && *variable.start == bound.value) continue;
    throw std::invalid_argument(
        "the system binds " + component.name + "." + variable.name + " = " + model::to_text(bound.value) +
        (variable.start ? ", not the unit's start value " + model::to_text(*variable.start)
                        : ", a variable without start value") +
        ": a unit run alone from its _in.csv would not see it (the cross-check has no parameters)");
  }
}

UnitInputs unit_inputs(const SystemComponent& component, std::size_t index) {
  UnitInputs unit;
  unit.component = index;
  const auto& variables = component.model().variables;
  for (std::size_t v = 0; v < variables.size(); ++v) {
    const auto& variable = variables[v];
    if (variable.causality != model::Causality::Input) continue;
    const std::size_t column = unit.variables.size();
    switch (variable.type) {
      case VariableType::Real:
        unit.real_vr.push_back(variable.value_reference);
        unit.real_column.push_back(column);
        break;
      case VariableType::Integer:
      case VariableType::Enumeration:
        unit.integer_vr.push_back(variable.value_reference);
        unit.integer_column.push_back(column);
        break;
      case VariableType::Boolean:
        unit.boolean_vr.push_back(variable.value_reference);
        unit.boolean_column.push_back(column);
        break;
      case VariableType::String:
        throw std::invalid_argument(component.name + "." + variable.name +
                                    " is a String input, which the cross-check's CSV cannot carry");
    }
    unit.variables.push_back(v);
    unit.types.push_back(variable.type);
  }
  return unit;
}

// Row n holds the values read after the step from t_n (those set before it) at t_n; the last
// row repeats them at the stop time, so the table spans the whole run.
std::string input_csv(const UnitInputs& unit, const model::ModelDescription& model, std::span<const double> times) {
  std::string text = "\"time\"";
  for (const std::size_t v : unit.variables) text += "," + csv_name(model.variables[v].name);
  text += "\n";
  auto row = [&](double time, const std::vector<double>& values) {
    text += format_number(time);
    for (std::size_t c = 0; c < values.size(); ++c) {
      text += ",";
      text += unit.types[c] == VariableType::Boolean ? (values[c] != 0.0 ? "1" : "0") : format_number(values[c]);
    }
    text += "\n";
  };
  for (std::size_t n = 0; n + 1 < times.size(); ++n) row(times[n], unit.rows[n + 1]);
  row(times.back(), unit.rows.back());
  return text;
}

std::string ref_opt(const RunSettings& settings, double tolerance) {
  return "StartTime, " + format_number(settings.start) + "\nStopTime, " + format_number(settings.stop) +
         "\nStepSize, " + format_number(settings.step) + "\nRelTol, " + format_number(tolerance) +
         "\nOutputIntervalLength, " + format_number(*settings.output_interval) + "\n";
}

// The largest |reference - coupled| over the reference's rows and columns; the coupled run was
// recorded at every communication point, so each reference time is one of its times.
Deviation compare_with_coupled(const RowCollector& ref, const PortRecorder& coupled, const std::string& component) {
  Deviation worst;
  std::vector<std::optional<std::size_t>> slots;
  for (const auto& channel : ref.channels()) slots.push_back(coupled.channel(component + "." + channel.name));
  for (std::size_t r = 0; r < ref.times.size(); ++r) {
    const auto at = std::lower_bound(coupled.times.begin(), coupled.times.end(), ref.times[r]);
    if (at == coupled.times.end() || *at != ref.times[r]) {
      throw std::logic_error("export-cross-check: reference time " + format_number(ref.times[r]) +
                             " is not a communication point of the coupled run");
    }
    const auto& row = coupled.outputs[static_cast<std::size_t>(at - coupled.times.begin())];
    for (std::size_t c = 0; c < slots.size(); ++c) {
      if (!slots[c]) {
        throw std::logic_error("export-cross-check: " + component + "." + ref.channels()[c].name +
                               " was not recorded in the coupled run");
      }
      const double d = std::abs(ref.rows[r][c] - row[*slots[c]]);
      if (d > worst.value || std::isnan(d)) worst = {d, ref.channels()[c].name, ref.times[r]};
    }
  }
  return worst;
}

std::string readme(const UnitExport& unit, const model::ModelDescription& model, const RunSettings& settings,
                   std::string_view system_name) {
  const std::string n = unit.name;
  const std::string tolerance = unit.tolerance ? format_number(*unit.tolerance) : "";
  std::string text;
  text += "# " + n + "\n\n";
  text += model.description + "\n\n";
  text += "Exported by dualcap " DUALCAP_VERSION " (`dualcap export-cross-check`), FMI 2.0 co-simulation, linux64.\n";
  text += "The unit is the component `" + unit.component + "` of the " + std::string(system_name) +
          " system, the co-simulation of a dual-arm space robot capturing a spinning target by repeated impacts.\n\n";
  text += "## Files\n\n";
  text += "- `" + n + ".fmu`: the unit as built.\n";
  text += "- `" + n + "_in.csv`: its " + std::to_string(unit.input_count) +
          " inputs as they arrive at its ports in Case 3 of the paper (the system's default parameter binding), "
          "coupled by dualcap's master (Gauss-Seidel, fixed communication step " + format_number(settings.step) +
          " s). One row per communication point t_n holds the values set before the step from t_n. The inputs are "
          "sampled and held over each step, so an importer that sets the inputs at the start of each step (linear "
          "interpolation between rows lands on the rows themselves) reproduces the coupled run exactly. The last row "
          "repeats the last values at the stop time.\n";
  text += "- `" + n + "_ref.csv`: its " + std::to_string(unit.output_count) + " outputs every " +
          format_number(*settings.output_interval) +
          " s, computed by dualcap running the unit alone on `" + n + "_in.csv` with the settings of `" + n +
          "_ref.opt`. All outputs are given (the rules recommend at most 10): the unit is checked on all of them.\n";
  text += "- `" + n + "_ref.opt`: StartTime, StopTime, StepSize (the fixed communication step), RelTol (the unit's "
          "DefaultExperiment tolerance, handed to fmi2SetupExperiment with toleranceDefined), "
          "OutputIntervalLength.\n\n";
  text += "## Reproduce\n\n";
  text += "```\ndualcap simulate " + n + ".fmu --input " + n + "_in.csv --start " + format_number(settings.start) +
          " --stop " + format_number(settings.stop) + " --step " + format_number(settings.step) +
          " --output-interval " + format_number(*settings.output_interval) +
          (tolerance.empty() ? "" : " --tolerance " + tolerance) + " --output " + n + "_out.csv\n```\n\n";
  text += "gives `" + n + "_ref.csv` bit for bit. With FMPy: `fmpy simulate " + n + ".fmu --input-file " + n +
          "_in.csv --start-time " + format_number(settings.start) + " --stop-time " + format_number(settings.stop) +
          " --step-size " + format_number(settings.step) + " --output-interval " +
          format_number(*settings.output_interval) + (tolerance.empty() ? "" : " --relative-tolerance " + tolerance) +
          "`.\n\n";
  text += "Against the unit's outputs in the coupled Case 3 run (the same times), the largest deviation of `" + n +
          "_ref.csv` is " + format_number(unit.coupled.value) + where(unit.coupled) + ".\n";
  return text;
}

void check_size(const std::filesystem::path& file, std::uintmax_t size, std::uintmax_t limit) {
  if (size <= limit) return;
  throw std::invalid_argument(file.string() + " would be " + std::to_string(size) +
                              " bytes, above the cross-check's limit of " + std::to_string(limit) +
                              ": give a shorter --stop or a longer --output-interval");
}

int export_units(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kExportSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kExportSyntax).c_str(), stdout);
    return 0;
  }
  // Numbers and the target are checked before the system is unpacked: a typo costs nothing.
  for (const auto* flag : {"--stop", "--step", "--output-interval"}) (void)args.number(flag);
  const std::filesystem::path root =
      std::filesystem::path(args.operands().front()) / "fmus" / "2.0" / "cs" / "linux64" / "dualcap" / DUALCAP_VERSION;
  {
    std::error_code error;
    if (std::filesystem::exists(root, error) && !std::filesystem::is_empty(root, error) && !args.has("--force")) {
      throw std::invalid_argument(root.string() + " exists and is not empty: give --force to replace the units' files");
    }
  }
  const std::filesystem::path system_file = args.value("--system").value_or(default_capture_system().string());
  if (!args.has("--system") && !std::filesystem::exists(system_file)) {
    throw std::invalid_argument("no capture system at " + system_file.string() +
                                " (build the target capture_ssp, or give --system FILE)");
  }

  const auto package = ssp::SystemPackage::open(system_file);
  const System system = System::load(package.structure());
  RunSettings settings;
  settings.start = system.start_time().value_or(0.0);
  settings.stop = args.number("--stop").value_or(settings.start + kDefaultStop);
  settings.step = args.number("--step").value_or(system.hints().step_size.value_or(1e-3));
  settings.output_interval = args.number("--output-interval").value_or(kDefaultOutputInterval);
  if (!(settings.stop > settings.start)) {
    throw UsageError("--stop " + model::to_text(settings.stop) + " is not after the start time " +
                     model::to_text(settings.start));
  }
  check_step_fits_run(settings.stop - settings.start, settings.step, true,
                      {args.has("--step") ? "--step" : "the system's step", "the run from start to --stop", ""});
  check_output_interval(*settings.output_interval, settings.step, "--output-interval");

  // The coupled run: Case 3 as `dualcap simulate` runs the system, observed at every point.
  std::vector<UnitInputs> inputs;
  for (std::size_t c = 0; c < system.components().size(); ++c) {
    require_bindings_at_start_values(system.components()[c]);
    inputs.push_back(unit_inputs(system.components()[c], c));
  }
  // Refused before the run when even the shortest cells ("0,") could not fit one _in.csv.
  const double rows = std::floor((settings.stop - settings.start) / settings.step) + 1.0;
  for (const auto& unit : inputs) {
    const double least = rows * 2.0 * static_cast<double>(unit.variables.size() + 1);
    if (least > static_cast<double>(kCsvLimit)) {
      throw std::invalid_argument("one row per communication step from " + model::to_text(settings.start) + " to " +
                                  model::to_text(settings.stop) + " does not fit the 1 MB of " +
                                  system.components()[unit.component].model().model_name +
                                  "_in.csv: give a shorter --stop or a longer --step");
    }
  }
  SystemSetup setup;
  if (system.hints().algorithm) setup.algorithm = *parse_coupling_algorithm(*system.hints().algorithm);
  SystemSimulation coupled(system, std::move(setup));
  PortRecorder recorder(coupled, inputs);
  {
    Observer* observers[] = {&recorder};
    RunSettings every_point = settings;
    every_point.output_interval.reset();
    (void)master::run(coupled, every_point, observers);
  }

  // Each unit alone on its inputs: the reference, with the settings an importer reads from _ref.opt.
  std::vector<UnitExport> units;
  for (std::size_t c = 0; c < system.components().size(); ++c) {
    const auto& component = system.components()[c];
    const auto& model = component.model();
    UnitExport unit;
    unit.name = model.model_name;
    unit.component = component.name;
    unit.fmu_file = component.fmu->file();
    unit.fmu_bytes = read_bytes(unit.fmu_file);
    unit.in_csv = input_csv(inputs[c], model, recorder.times);
    unit.input_count = inputs[c].variables.size();
    unit.tolerance = model.default_experiment.tolerance;

    const auto fmu = Fmu::load(unit.fmu_file);
    SingleFmuSetup alone;
    alone.inputs = InputTable::parse(unit.in_csv, fmu->model(), unit.name + "_in.csv");
    alone.tolerance = unit.tolerance;
    SingleFmuSimulation simulation(fmu, std::move(alone));
    MemoryStream memory;
    CsvWriter writer(memory.stream(), unit.name + "_ref.csv");
    RowCollector rows;
    Observer* observers[] = {&writer, &rows};
    (void)master::run(simulation, settings, observers);
    unit.ref_csv = memory.text();
    unit.output_count = rows.channels().size();
    unit.coupled = compare_with_coupled(rows, recorder, component.name);
    // RelTol is required; a unit without a DefaultExperiment tolerance has no solver to give it to.
    unit.ref_opt = ref_opt(settings, unit.tolerance.value_or(1e-6));
    unit.readme = readme(unit, model, settings, system.name());
    units.push_back(std::move(unit));
  }

  struct File {
    std::filesystem::path path;
    const std::string* content;
  };
  std::vector<File> files;
  for (const auto& unit : units) {
    const auto folder = root / unit.name;
    files.push_back({folder / (unit.name + ".fmu"), &unit.fmu_bytes});
    files.push_back({folder / (unit.name + "_in.csv"), &unit.in_csv});
    files.push_back({folder / (unit.name + "_ref.csv"), &unit.ref_csv});
    files.push_back({folder / (unit.name + "_ref.opt"), &unit.ref_opt});
    files.push_back({folder / "ReadMe.md", &unit.readme});
  }
  for (const auto& file : files) {
    check_size(file.path, file.content->size(), file.path.extension() == ".fmu" ? kFmuLimit : kCsvLimit);
  }
  // Every file is checked before the first is written; each appears whole (AtomicFile).
  for (const auto& unit : units) std::filesystem::create_directories(root / unit.name);
  for (const auto& file : files) write_file_atomically(file.path, *file.content);

  std::printf("%s/\n", root.string().c_str());
  for (std::size_t u = 0; u < units.size(); ++u) {
    std::printf("  %s/\n", units[u].name.c_str());
    for (std::size_t f = 5 * u; f < 5 * u + 5; ++f) {
      std::printf("    %-28s %9zu bytes\n", files[f].path.filename().string().c_str(), files[f].content->size());
    }
    std::printf("    reference against the coupled run: largest deviation %s%s\n",
                format_number(units[u].coupled.value).c_str(), where(units[u].coupled).c_str());
  }
  return 0;
}

}  // namespace cross_check
}  // namespace

int export_cross_check_main(std::span<const std::string_view> words) { return cross_check::export_units(words); }

}  // namespace dualcap::cli
