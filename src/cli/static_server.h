// A tiny static HTTP/1.1 server for `boundlod view`: GET and HEAD only, on 127.0.0.1 only, one
// thread per connection, one request per connection (`Connection: close`). Enough for a browser
// on the same machine to load a page, its modules and one model; not a general web server.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace boundlod::cli {

struct StaticSite {
  // URL path prefix ("/node_modules/") → directory it maps to; the longest matching prefix wins.
  std::map<std::string, std::filesystem::path> directories;
  // Exact URL paths ("/model.glb") → one file each.
  std::map<std::string, std::filesystem::path> files;
  // What "/" serves (a path below one of the directories' prefixes, e.g. "/index.html").
  std::string index = "/index.html";
};

// The MIME type for a file name, by extension; application/octet-stream when unknown.
std::string_view content_type(const std::filesystem::path& file);

// The file a request path (already without query and fragment) names, or nothing when the path is
// malformed, escapes its directory (".." segments, percent-encoded or not, symlinks out of the
// tree), names a hidden file, or is not a regular file.
std::optional<std::filesystem::path> resolve_request(const StaticSite& site, std::string_view url_path);

// Binds 127.0.0.1:port (0 = a free port chosen by the kernel) and listens. Returns the socket and
// the port actually bound; throws std::runtime_error with the reason when the port is unavailable.
struct Listener {
  int fd = -1;
  uint16_t port = 0;
};
Listener listen_localhost(uint16_t port);

// Serves the site on the listener until the process is stopped (never returns).
[[noreturn]] void serve_forever(const Listener& listener, const StaticSite& site);

}  // namespace boundlod::cli
