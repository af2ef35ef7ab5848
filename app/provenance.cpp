#include "app/provenance.hpp"

#include <nettle/sha2.h>

#include <cstdint>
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
  sha256_ctx context;
  sha256_init(&context);
  sha256_update(&context, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  std::uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&context, SHA256_DIGEST_SIZE, digest);
  static const char* const kHex = "0123456789abcdef";
  std::string hex;
  for (const std::uint8_t byte : digest) {
    hex += kHex[byte >> 4];
    hex += kHex[byte & 0x0f];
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
