#include "app/provenance.hpp"

#include <openssl/evp.h>

#include <ctime>
#include <fstream>
#include <sstream>

#include "cosim/core/error.hpp"

namespace cosim {

namespace {

std::string file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw InputError(file.string() + ": cannot read the scenario file for its SHA-256");
  return bytes.str();
}

std::string iso8601_utc(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[sizeof "2026-12-16T17:56:03Z"];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr) != 1) {
    throw Error("SHA-256: OpenSSL's digest failed");
  }
  static const char* const kHex = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < size; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 0x0f];
  }
  return hex;
}

std::string file_sha256(const std::filesystem::path& file) { return sha256_hex(file_bytes(file)); }

nlohmann::json provenance_json(const std::filesystem::path& scenario_file,
                               const std::vector<std::string>& overrides, const RunStart& start) {
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start.steady;
  return {{"scenario_file", std::filesystem::absolute(scenario_file).lexically_normal().string()},
          {"scenario_sha256", file_sha256(scenario_file)},
          {"overrides", overrides},
          {"started_utc", iso8601_utc(start.utc)},
          {"wall_time_s", wall.count()}};
}

}  // namespace cosim
