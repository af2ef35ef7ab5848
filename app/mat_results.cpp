#include "app/mat_results.hpp"

#include <cctype>
#include <limits>
#include <vector>

#include "app/modules/mat_module_api.h"
#include "app/optional_module.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {
namespace {

constexpr std::size_t kMatlabNameMax = 63;  // namelengthmax

// The MAT writer module, loaded on the first results.mat (optional_module.hpp).
const CosimMatApi& mat_api() {
  static const CosimMatApi* api = [] {
    using Entry = const CosimMatApi* (*)();
    const auto entry = reinterpret_cast<Entry>(optional_module_symbol(
        "libcosim_mat.so", COSIM_MAT_MODULE, "cosim_mat_api", "results.mat (--format mat)"));
    return entry();
  }();
  return *api;
}

class MatWriter {
 public:
  MatWriter(const std::filesystem::path& file, const std::filesystem::path& shown)
      : api_(mat_api()), shown_(shown), mat_(api_.create(file.c_str())) {
    if (!mat_) fail("matio cannot create the file");
  }
  ~MatWriter() {
    if (mat_) api_.close(mat_);
  }
  MatWriter(const MatWriter&) = delete;
  MatWriter& operator=(const MatWriter&) = delete;

  void column(const std::string& name, const std::vector<double>& values) {
    check(api_.write_column(mat_, name.c_str(), values.data(), values.size()), name);
  }
  void text(const std::string& name, const std::string& text) {
    check(api_.write_text(mat_, name.c_str(), text.data(), text.size()), name);
  }
  void scalar_struct(const std::string& name, const std::vector<std::string>& fields,
                     const std::vector<double>& values) {
    std::vector<const char*> field_names;
    for (const std::string& f : fields) field_names.push_back(f.c_str());
    check(api_.write_scalar_struct(mat_, name.c_str(), field_names.data(), values.data(),
                                   values.size()),
          name);
  }
  // Closes the file; only then is it complete.
  void close() {
    CosimMatFile* mat = mat_;
    mat_ = nullptr;
    if (api_.close(mat) != 0) fail("matio cannot close the file");
  }

 private:
  void check(int status, const std::string& name) const {
    if (status != 0) fail("matio cannot write the variable " + name);
  }
  [[noreturn]] void fail(const std::string& reason) const {
    throw Error("cannot write " + shown_.string() + ": " + reason);
  }

  const CosimMatApi& api_;
  std::filesystem::path shown_;
  CosimMatFile* mat_;
};

// matlab_name(raw), refused when an earlier name of the same scope already maps to it.
std::string unique_matlab_name(const std::string& raw, std::vector<std::string>& taken,
                               const std::filesystem::path& file) {
  const std::string name = matlab_name(raw);
  for (const std::string& t : taken) {
    if (t == name) {
      throw Error("cannot write " + file.string() + ": '" + raw + "' and another column or " +
                  "metric are both named " + name + " in MATLAB");
    }
  }
  taken.push_back(name);
  return name;
}

}  // namespace

std::string matlab_name(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
    // One '_' for a run of characters a name cannot hold, none at the end.
    if (keep) {
      out += c;
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  if (out.empty() || std::isalpha(static_cast<unsigned char>(out.front())) == 0) out = "x_" + out;
  if (out.size() > kMatlabNameMax) out.resize(kMatlabNameMax);
  return out;
}

void write_results_mat(const std::filesystem::path& file, const std::string& scenario_name,
                       const MemoryLog& trace, const nlohmann::json& metrics) {
  AtomicFile atomic(file);
  MatWriter mat(atomic.temporary_path(), file);

  const std::vector<std::pair<std::string, const std::vector<double>*>> signals = {
      {"t", &trace.t_s},
      {"r", &trace.r},
      {"y", &trace.y},
      {"y_meas", &trace.y_meas},
      {"u", &trace.u}};
  std::vector<std::string> variable_names = {"metrics", "scenario"};
  for (const auto& [raw, column] : signals) {
    const std::string name = unique_matlab_name(raw, variable_names, file);
    mat.column(name, *column);
  }
  for (std::size_t i = 0; i < trace.states.size(); ++i) {
    const std::string name = unique_matlab_name(trace.state_names[i], variable_names, file);
    mat.column(name, trace.states[i]);
  }

  std::vector<std::string> field_names;
  std::vector<double> values;
  for (const auto& [label, value] : metrics.items()) {
    unique_matlab_name(label, field_names, file);  // appends to field_names
    values.push_back(value.is_number() ? value.get<double>()
                                       : std::numeric_limits<double>::quiet_NaN());
  }
  mat.scalar_struct("metrics", field_names, values);
  mat.text("scenario", scenario_name);
  mat.close();
  atomic.commit();
}

}  // namespace cosim
