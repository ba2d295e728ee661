#include "io/atomic_file.h"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace sf::io {

bool cannotWrite(Diagnostics& diag, const std::string& path, const std::string& reason) {
  diag.error(Code::Io, "Cannot write '" + path + "': " + reason + ".");
  return false;
}

bool writeFileAtomically(const std::string& path, const std::string& content, Diagnostics& diag) {
  namespace fs = std::filesystem;
  fs::path tmp(path);
  tmp += ".saving";
  std::error_code ec;
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return cannotWrite(diag, path, errno ? std::generic_category().message(errno) : "it cannot be opened");
    out << content;
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      return cannotWrite(diag, path, "the write failed (disk full?)");
    }
  }
  return replaceWithTemporary(tmp.string(), path, diag);
}

bool replaceWithTemporary(const std::string& tmp, const std::string& path, Diagnostics& diag) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (!ec) return true;
  const std::string why = ec.message();
  std::filesystem::remove(tmp, ec);
  return cannotWrite(diag, path, why);
}

}  // namespace sf::io
