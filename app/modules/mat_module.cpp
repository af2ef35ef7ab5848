// libcosim_mat.so: the MAT 5 writing of results.mat (app/mat_results.cpp) through matio.
#include <matio.h>

#include <memory>
#include <vector>

#include "app/modules/mat_module_api.h"

struct CosimMatFile {
  mat_t* mat;
};

namespace {

struct MatVarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatVar = std::unique_ptr<matvar_t, MatVarFreer>;

// The variables point at data owned by the caller (MAT_F_DONT_COPY_DATA): it lives until
// the variable is written, inside the call that wrote it.
MatVar double_matrix(const char* name, const double* values, size_t rows) {
  size_t dims[2] = {rows, 1};
  return MatVar(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                              const_cast<double*>(values), MAT_F_DONT_COPY_DATA));
}

int written(CosimMatFile* file, MatVar var) {
  if (!var) return 1;
  return Mat_VarWrite(file->mat, var.get(), MAT_COMPRESSION_NONE) == 0 ? 0 : 1;
}

CosimMatFile* create(const char* path) {
  mat_t* mat = Mat_CreateVer(path, "cosim results", MAT_FT_MAT5);
  return mat ? new CosimMatFile{mat} : nullptr;
}

int write_column(CosimMatFile* file, const char* name, const double* values, size_t count) {
  return written(file, double_matrix(name, values, count));
}

int write_text(CosimMatFile* file, const char* name, const char* text, size_t size) {
  size_t dims[2] = {1, size};
  return written(file, MatVar(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims,
                                            const_cast<char*>(text), MAT_F_DONT_COPY_DATA)));
}

int write_scalar_struct(CosimMatFile* file, const char* name, const char* const* fields,
                        const double* values, size_t count) {
  size_t dims[2] = {1, 1};
  std::vector<const char*> names(fields, fields + count);
  MatVar s(Mat_VarCreateStruct(name, 2, dims, names.data(), static_cast<unsigned>(count)));
  if (!s) return 1;
  for (size_t i = 0; i < count; ++i) {
    // The struct owns (and frees) its field variables.
    MatVar field = double_matrix(fields[i], &values[i], 1);
    if (!field) return 1;
    Mat_VarSetStructFieldByName(s.get(), fields[i], 0, field.release());
  }
  return written(file, std::move(s));
}

int close(CosimMatFile* file) {
  const int status = Mat_Close(file->mat);
  delete file;
  return status == 0 ? 0 : 1;
}

constexpr CosimMatApi kApi{create, write_column, write_text, write_scalar_struct, close};

}  // namespace

extern "C" __attribute__((visibility("default"))) const CosimMatApi* cosim_mat_api(void) {
  return &kApi;
}
