#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "bodyfollow/config/yaml_reader.hpp"

namespace bodyfollow::config::detail {

std::string read_source_file(const std::filesystem::path& path) {
  auto fail = [&](std::string message) -> ConfigError {
    return ConfigError(path.string(), {{"", std::move(message)}});
  };
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw fail("is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail("cannot open the file (" + std::generic_category().message(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw fail("cannot read the file");
  return text.str();
}

}  // namespace bodyfollow::config::detail
