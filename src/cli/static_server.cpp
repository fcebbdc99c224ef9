// The static HTTP/1.1 server of `boundlod view` (static_server.h): plain POSIX sockets.
#include "cli/static_server.h"

#include <arpa/inet.h>
#include <fmt/core.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace boundlod::cli {
namespace {

namespace fs = std::filesystem;

// A request head larger than this is refused (431); real ones from a browser are < 2 KiB.
constexpr size_t kMaxHeadBytes = 16 * 1024;
// Connections served at once; a browser opens about six per host, so this only stops a runaway.
constexpr int kMaxConnections = 64;
// An idle connection (a browser's speculative preconnect) is dropped after this long.
constexpr int kReceiveTimeoutSeconds = 10;

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// RFC 3986 percent-decoding; nothing for a bad escape or an encoded NUL.
std::optional<std::string> percent_decode(std::string_view s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size()) return std::nullopt;
    const int hi = hex_value(s[i + 1]), lo = hex_value(s[i + 2]);
    if (hi < 0 || lo < 0 || (hi == 0 && lo == 0)) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

// The relative path below a directory for "a/b/c", refusing "..", "." and hidden names (dot
// files: node_modules/.package-lock.json, editor swap files) and backslashes.
std::optional<fs::path> safe_relative(std::string_view rest) {
  fs::path rel;
  size_t start = 0;
  while (start <= rest.size()) {
    size_t end = rest.find('/', start);
    if (end == std::string_view::npos) end = rest.size();
    const std::string_view seg = rest.substr(start, end - start);
    if (!seg.empty()) {
      if (seg[0] == '.' || seg.find('\\') != std::string_view::npos) return std::nullopt;
      rel /= fs::path(std::string(seg));
    }
    start = end + 1;
  }
  if (rel.empty()) return std::nullopt;
  return rel;
}

// True when `file` (canonical) lies inside `dir` (canonical): symlinks cannot lead out.
bool inside(const fs::path& file, const fs::path& dir) {
  const fs::path rel = file.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

std::optional<fs::path> regular_file(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  return p;
}

}  // namespace

std::string_view content_type(const fs::path& file) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 11> kTypes{{
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".json", "application/json"},
      {".glb", "model/gltf-binary"},
      {".gltf", "model/gltf+json"},
      {".png", "image/png"},
      {".css", "text/css; charset=utf-8"},
      {".wasm", "application/wasm"},
      {".svg", "image/svg+xml"},
      {".map", "application/json"},
  }};
  const std::string ext = file.extension().string();
  for (const auto& [e, type] : kTypes)
    if (ext == e) return type;
  return "application/octet-stream";
}

std::optional<fs::path> resolve_request(const StaticSite& site, std::string_view url_path) {
  const std::optional<std::string> decoded = percent_decode(url_path);
  if (!decoded || decoded->empty() || (*decoded)[0] != '/') return std::nullopt;
  const std::string path = *decoded == "/" ? site.index : *decoded;
  if (auto it = site.files.find(path); it != site.files.end()) return regular_file(it->second);
  const std::pair<const std::string, fs::path>* best = nullptr;
  for (const auto& entry : site.directories)
    if (path.starts_with(entry.first) && (!best || entry.first.size() > best->first.size())) best = &entry;
  if (!best) return std::nullopt;
  const std::optional<fs::path> rel = safe_relative(std::string_view(path).substr(best->first.size()));
  if (!rel) return std::nullopt;
  std::error_code ec;
  const fs::path root = fs::canonical(best->second, ec);
  if (ec) return std::nullopt;
  const fs::path file = fs::weakly_canonical(root / *rel, ec);
  if (ec || !inside(file, root)) return std::nullopt;
  return regular_file(file);
}

namespace {

struct Request {
  std::string method, path;
};

bool send_all(int fd, std::string_view data) {
  while (!data.empty()) {
    // MSG_NOSIGNAL: a browser closing early must not kill the server with SIGPIPE.
    const ssize_t n = ::send(fd, data.data(), data.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

// Reads up to the blank line that ends the head; the status to answer with when that fails.
int read_head(int fd, std::string& head) {
  std::array<char, 4096> buf;
  while (head.find("\r\n\r\n") == std::string::npos) {
    if (head.size() > kMaxHeadBytes) return 431;
    const ssize_t n = ::recv(fd, buf.data(), buf.size(), 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return 0;  // closed or timed out: nothing to answer
    head.append(buf.data(), static_cast<size_t>(n));
  }
  return 200;
}

// "GET /a/b?x=1 HTTP/1.1" → method and path (query and fragment dropped); 400 when malformed.
int parse_request_line(const std::string& head, Request& req) {
  const std::string line = head.substr(0, head.find("\r\n"));
  const size_t sp1 = line.find(' '), sp2 = line.rfind(' ');
  if (sp1 == std::string::npos || sp2 == sp1) return 400;
  req.method = line.substr(0, sp1);
  std::string target = line.substr(sp1 + 1, sp2 - sp1 - 1);
  if (!line.substr(sp2 + 1).starts_with("HTTP/1.")) return 400;
  target = target.substr(0, target.find_first_of("?#"));
  if (target.empty() || target[0] != '/') return 400;
  req.path = target;
  if (req.method != "GET" && req.method != "HEAD") return 405;
  return 200;
}

std::string_view reason(int status) {
  switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 431: return "Request Header Fields Too Large";
    case 503: return "Service Unavailable";
    default: return "Internal Server Error";
  }
}

std::string head_of(int status, std::string_view type, uintmax_t length) {
  std::string h = fmt::format("HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\n", status,
                              reason(status), type, length);
  if (status == 405) h += "Allow: GET, HEAD\r\n";
  // no-cache: re-running `boundlod lod` and reloading the page shows the new file.
  h += "Cache-Control: no-cache\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n";
  return h;
}

void send_error(int fd, int status, const Request& req) {
  const std::string body = fmt::format("{} {}\n", status, reason(status));
  send_all(fd, head_of(status, "text/plain; charset=utf-8", body.size()) + (req.method == "HEAD" ? "" : body));
  fmt::print(stderr, "view: {} {} {}\n", status, req.method.empty() ? "-" : req.method, req.path);
}

void send_file(int fd, const fs::path& file, const Request& req) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  const uintmax_t size = fs::file_size(file, ec);
  if (!in || ec) return send_error(fd, 404, req);
  if (!send_all(fd, head_of(200, content_type(file), size)) || req.method == "HEAD") return;
  std::array<char, 64 * 1024> buf;
  while (in) {
    in.read(buf.data(), buf.size());
    if (in.gcount() > 0 && !send_all(fd, std::string_view(buf.data(), static_cast<size_t>(in.gcount())))) return;
  }
}

void handle_connection(int fd, const StaticSite& site) {
  timeval timeout{kReceiveTimeoutSeconds, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  std::string head;
  Request req;
  int status = read_head(fd, head);
  if (status == 200) status = parse_request_line(head, req);
  if (status == 200) {
    if (const std::optional<fs::path> file = resolve_request(site, req.path)) send_file(fd, *file, req);
    else send_error(fd, 404, req);
  } else if (status != 0) {
    send_error(fd, status, req);
  }
  ::close(fd);
}

}  // namespace

Listener listen_localhost(uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(fmt::format("socket: {}", std::strerror(errno)));
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // never reachable from another machine
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 64) != 0) {
    const int err = errno;
    ::close(fd);
    throw std::runtime_error(fmt::format("cannot listen on 127.0.0.1:{}: {}", port, std::strerror(err)));
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  return {fd, ntohs(addr.sin_port)};
}

void serve_forever(const Listener& listener, const StaticSite& site) {
  static std::atomic<int> active{0};
  for (;;) {
    const int fd = ::accept4(listener.fd, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;  // EINTR, or a connection reset before it was accepted
    if (active.load() >= kMaxConnections) {
      send_error(fd, 503, Request{});
      ::close(fd);
      continue;
    }
    ++active;
    // One thread per connection: an idle preconnected socket must not hold up the others.
    std::thread([fd, &site] {
      handle_connection(fd, site);
      --active;
    }).detach();
  }
}

}  // namespace boundlod::cli
