#include "common/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <vector>

namespace qmap::tool {

AtomicWrite write_file_atomically(const std::string& path, const std::string& content, bool replace) {
  AtomicWrite r;
  auto fail = [&r](AtomicWrite::Failure f, int e) {
    r.failure = f;
    r.error_number = e;
    return r;
  };
  const auto slash = path.find_last_of('/');
  const std::string prefix = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  r.dir = prefix.empty() ? "." : prefix;
  if (base.empty()) return fail(AtomicWrite::Failure::NamesDirectory, 0);
  const std::string tmpl = prefix + "." + base + ".tmp-XXXXXX";
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) return fail(AtomicWrite::Failure::Create, errno);
  const std::string tmp(name.data());
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);

  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      close(fd);
      unlink(tmp.c_str());
      return fail(AtomicWrite::Failure::Write, e);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (close(fd) != 0) {
    const int e = errno;
    unlink(tmp.c_str());
    return fail(AtomicWrite::Failure::Write, e);
  }
  if (replace) {
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
      const int e = errno;
      unlink(tmp.c_str());
      return fail(AtomicWrite::Failure::Move, e);
    }
    return r;
  }
  const int linked = link(tmp.c_str(), path.c_str());
  const int e = errno;
  unlink(tmp.c_str());
  if (linked != 0) return fail(e == EEXIST ? AtomicWrite::Failure::Exists : AtomicWrite::Failure::Move, e);
  return r;
}

}  // namespace qmap::tool
