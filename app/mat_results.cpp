#include "app/mat_results.hpp"

#include <matio.h>

#include <cctype>
#include <limits>
#include <memory>
#include <vector>

#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {
namespace {

constexpr std::size_t kMatlabNameMax = 63;  // namelengthmax

struct MatFileCloser {
  void operator()(mat_t* mat) const { Mat_Close(mat); }
};
struct MatVarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatFile = std::unique_ptr<mat_t, MatFileCloser>;
using MatVar = std::unique_ptr<matvar_t, MatVarFreer>;

// The variables point at data owned by the caller (MAT_F_DONT_COPY_DATA): it must live
// until the variable is written.
MatVar column_vector(const std::string& name, const std::vector<double>& column) {
  std::size_t dims[2] = {column.size(), 1};
  return MatVar(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                              const_cast<double*>(column.data()), MAT_F_DONT_COPY_DATA));
}

MatVar scalar(const std::string& name, double* value) {
  std::size_t dims[2] = {1, 1};
  return MatVar(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, value,
                              MAT_F_DONT_COPY_DATA));
}

MatVar char_row(const std::string& name, const std::string& text) {
  std::size_t dims[2] = {1, text.size()};
  return MatVar(Mat_VarCreate(name.c_str(), MAT_C_CHAR, MAT_T_UINT8, 2, dims,
                              const_cast<char*>(text.data()), MAT_F_DONT_COPY_DATA));
}

class MatWriter {
 public:
  MatWriter(const std::filesystem::path& file, const std::filesystem::path& shown)
      : shown_(shown), mat_(Mat_CreateVer(file.c_str(), "cosim results", MAT_FT_MAT5)) {
    if (!mat_) fail("matio cannot create the file");
  }

  void write(MatVar var, const std::string& name) {
    if (!var) fail("matio cannot create the variable " + name);
    if (Mat_VarWrite(mat_.get(), var.get(), MAT_COMPRESSION_NONE) != 0) {
      fail("matio cannot write the variable " + name);
    }
  }

  // Closes the file; only then is it complete.
  void close() { mat_.reset(); }

 private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw Error("cannot write " + shown_.string() + ": " + reason);
  }

  std::filesystem::path shown_;
  MatFile mat_;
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
    mat.write(column_vector(name, *column), name);
  }
  for (std::size_t i = 0; i < trace.states.size(); ++i) {
    const std::string name = unique_matlab_name(trace.state_names[i], variable_names, file);
    mat.write(column_vector(name, trace.states[i]), name);
  }

  std::vector<std::string> field_names;
  std::vector<double> values;
  for (const auto& [label, value] : metrics.items()) {
    unique_matlab_name(label, field_names, file);  // appends to field_names
    values.push_back(value.is_number() ? value.get<double>()
                                       : std::numeric_limits<double>::quiet_NaN());
  }
  std::vector<const char*> fields;
  for (const std::string& f : field_names) fields.push_back(f.c_str());
  std::size_t dims[2] = {1, 1};
  MatVar metrics_struct(
      Mat_VarCreateStruct("metrics", 2, dims, fields.data(), static_cast<unsigned>(fields.size())));
  if (!metrics_struct) throw Error("cannot write " + file.string() + ": matio: metrics struct");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    // The struct owns (and frees) its field variables.
    Mat_VarSetStructFieldByName(metrics_struct.get(), fields[i], 0,
                                scalar(fields[i], &values[i]).release());
  }
  mat.write(std::move(metrics_struct), "metrics");
  mat.write(char_row("scenario", scenario_name), "scenario");
  mat.close();
  atomic.commit();
}

}  // namespace cosim
