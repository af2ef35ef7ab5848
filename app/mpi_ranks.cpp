#include "app/mpi_ranks.hpp"

#include <cstdlib>
#include <exception>

#include "app/modules/mpi_module_api.h"
#include "app/optional_module.hpp"

namespace cosim {

namespace {

// The ranks of the module's job. The callbacks catch every exception on this side of the
// C interface: a worker's becomes its reason, rank 0's is thrown again from run().
class ModuleRanks final : public SweepRanks {
 public:
  explicit ModuleRanks(const CosimMpiApi& api) : api_(api), job_(api.open()) {}
  ~ModuleRanks() override { api_.close(job_); }
  ModuleRanks(const ModuleRanks&) = delete;
  ModuleRanks& operator=(const ModuleRanks&) = delete;

  int size() const override { return api_.size(job_); }
  bool writes_results() const override { return api_.rank(job_) == 0; }

  void run(const std::vector<std::size_t>& items,
           const std::function<std::string(std::size_t)>& run_item,
           const std::function<void(std::size_t, const std::string&)>& item_done) override {
    Context context{run_item, item_done, {}, {}};
    const CosimMpiCallbacks callbacks{&context, run_one, one_done};
    if (api_.run(job_, items.data(), items.size(), &callbacks) != 0) {
      std::rethrow_exception(context.failure);
    }
  }

  [[noreturn]] void abort(int exit_status) override {
    api_.abort(job_, exit_status);
    std::abort();  // not reached: the module's abort does not return
  }

 private:
  struct Context {
    const std::function<std::string(std::size_t)>& run_item;
    const std::function<void(std::size_t, const std::string&)>& item_done;
    std::string text;            // the last item's text, or why it could not be run
    std::exception_ptr failure;  // what stopped item_done
  };

  static int run_one(void* c, size_t item, const char** text, size_t* size) {
    Context& context = *static_cast<Context*>(c);
    int status = 0;
    try {
      context.text = context.run_item(item);
    } catch (const std::exception& e) {
      context.text = e.what();
      status = 1;
    } catch (...) {
      context.text = "an exception that is not a std::exception";
      status = 1;
    }
    *text = context.text.data();
    *size = context.text.size();
    return status;
  }

  static int one_done(void* c, size_t item, const char* text, size_t size) {
    Context& context = *static_cast<Context*>(c);
    try {
      context.item_done(item, std::string(text, size));
      return 0;
    } catch (...) {
      context.failure = std::current_exception();
      return 1;
    }
  }

  const CosimMpiApi& api_;
  CosimMpiJob* job_;
};

}  // namespace

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

std::unique_ptr<SweepRanks> mpi_ranks() {
  using Entry = const CosimMpiApi* (*)();
  const auto entry = reinterpret_cast<Entry>(optional_module_symbol(
      "libcosim_mpi.so", COSIM_MPI_MODULE, "cosim_mpi_api", "a sweep under an MPI launcher"));
  return std::make_unique<ModuleRanks>(*entry());
}

}  // namespace cosim
