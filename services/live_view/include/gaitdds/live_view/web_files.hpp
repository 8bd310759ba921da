#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace gaitdds::live_view {

// A file of the built-in page, ready to send.
struct WebFile {
  std::string content_type;
  std::string body;
};

// The page's files under one folder: index.html, style.css and the bundle
// in dist/. Only those kinds of file are served, nothing outside the folder,
// nothing whose path has a component starting with '.' or is node_modules.
class WebFiles {
 public:
  explicit WebFiles(std::filesystem::path web_dir);

  // "/" is index.html; the query string is ignored. nullopt: not served.
  [[nodiscard]] std::optional<WebFile> get(std::string_view resource) const;
  // Empty when the page is complete; else what is missing (its bundle is built by scripts/install-deps.sh).
  [[nodiscard]] std::string missing_parts() const;
  [[nodiscard]] const std::filesystem::path& folder() const { return web_dir_; }

 private:
  std::filesystem::path web_dir_;
};

// The query parameter `name` of a resource ("/x?token=abc&y=1"), URL-decoded; nullopt when absent.
[[nodiscard]] std::optional<std::string> query_parameter(std::string_view resource, std::string_view name);

}  // namespace gaitdds::live_view
