#include "gaitdds/live_view/web_files.hpp"

#include <fstream>
#include <sstream>

namespace gaitdds::live_view {

namespace {

const std::map<std::string, std::string>& content_types() {
  static const std::map<std::string, std::string> types{{".html", "text/html; charset=utf-8"},
                                                        {".css", "text/css; charset=utf-8"},
                                                        {".js", "text/javascript; charset=utf-8"},
                                                        {".map", "application/json"},
                                                        {".svg", "image/svg+xml"},
                                                        {".png", "image/png"}};
  return types;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Percent-decoding; nullopt for a malformed escape.
std::optional<std::string> url_decode(std::string_view text) {
  std::string decoded;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%') {
      if (i + 2 >= text.size()) {
        return std::nullopt;
      }
      const int high = hex_digit(text[i + 1]);
      const int low = hex_digit(text[i + 2]);
      if (high < 0 || low < 0) {
        return std::nullopt;
      }
      decoded.push_back(static_cast<char>(high * 16 + low));
      i += 2;
    } else {
      decoded.push_back(text[i] == '+' ? ' ' : text[i]);
    }
  }
  return decoded;
}

}  // namespace

WebFiles::WebFiles(std::filesystem::path web_dir) : web_dir_(std::move(web_dir)) {}

std::optional<WebFile> WebFiles::get(std::string_view resource) const {
  const std::string_view path_part = resource.substr(0, resource.find('?'));
  const std::optional<std::string> decoded = url_decode(path_part);
  if (!decoded || decoded->empty() || decoded->front() != '/') {
    return std::nullopt;
  }
  std::filesystem::path relative = decoded->size() == 1 ? "index.html" : decoded->substr(1);
  for (const auto& part : relative) {
    const std::string name = part.string();
    if (name.empty() || name.front() == '.' || name == "node_modules") {
      return std::nullopt;  // also every "..": nothing outside the folder
    }
  }
  const auto type = content_types().find(relative.extension().string());
  if (type == content_types().end()) {
    return std::nullopt;
  }
  std::error_code not_there;
  if (!std::filesystem::is_regular_file(web_dir_ / relative, not_there)) {
    return std::nullopt;
  }
  std::ifstream file(web_dir_ / relative, std::ios::binary);
  if (!file) {
    return std::nullopt;
  }
  std::ostringstream body;
  body << file.rdbuf();
  return WebFile{type->second, body.str()};
}

std::string WebFiles::missing_parts() const {
  std::string missing;
  for (const char* part : {"index.html", "dist/live-view.js", "dist/uPlot.min.css"}) {
    if (!std::filesystem::is_regular_file(web_dir_ / part)) {
      missing += (missing.empty() ? "" : ", ") + (web_dir_ / part).string();
    }
  }
  return missing;
}

std::optional<std::string> query_parameter(std::string_view resource, std::string_view name) {
  const std::size_t question = resource.find('?');
  if (question == std::string_view::npos) {
    return std::nullopt;
  }
  std::string_view query = resource.substr(question + 1);
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    const std::size_t equals = pair.find('=');
    if (pair.substr(0, equals) == name) {
      return url_decode(equals == std::string_view::npos ? std::string_view{} : pair.substr(equals + 1));
    }
    query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
  }
  return std::nullopt;
}

}  // namespace gaitdds::live_view
