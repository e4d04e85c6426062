// An HTML page checked as a person sees it: Debian's headless Chromium loads it, a small script
// run after the page's load event counts the images that did not decode and the tables without
// body rows, and writes the verdict into the DOM, which --dump-dom prints. A second run keeps a
// screenshot of the page. Chromium runs with a fresh profile, without network or GPU, sandbox off
// (tests run as root on CI).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tests/support/run_command.hpp"

namespace vft::report_testing {

inline const char* const kChromium = "/usr/bin/chromium";

struct PageCheck {
  bool ran = false;  // the marker came back: Chromium loaded the page and ran the script
  int images = 0, broken_images = 0, tables = 0, empty_tables = 0;
  std::string problems;  // which image or table failed
  std::string output;    // what Chromium printed (for the failure message)
};

// The check script: after load, every <img> must be complete with a natural width (a missing or
// undecodable file has width 0), every <table> must have a row in <tbody> (or, without one, a
// row beyond the header).
inline const char* const kPageCheckScript = R"JS(
<script>
window.addEventListener('load', function () {
  var bad = [], imgs = document.images, broken = 0, empty = 0;
  for (var i = 0; i < imgs.length; ++i) {
    if (!imgs[i].complete || imgs[i].naturalWidth === 0) {
      ++broken; bad.push('image ' + imgs[i].getAttribute('src'));
    }
  }
  var tables = document.getElementsByTagName('table');
  for (var t = 0; t < tables.length; ++t) {
    var body = tables[t].tBodies.length ? tables[t].tBodies[0].rows.length
                                        : tables[t].rows.length - 1;
    if (body < 1) { ++empty; bad.push('table ' + t + ' has no rows'); }
  }
  var m = document.createElement('pre');
  m.id = 'vft-page-check';
  m.textContent = 'VFT-PAGE-CHECK images=' + imgs.length + ' broken=' + broken + ' tables=' +
      tables.length + ' empty=' + empty + ' problems=[' + bad.join('; ') + '] END';
  document.body.appendChild(m);
});
</script>
)JS";

inline std::string chromium_flags(const std::filesystem::path& profile) {
  return "--headless --no-sandbox --disable-gpu --disable-background-networking "
         "--disable-component-update --disable-sync --no-first-run --user-data-dir='" +
         profile.string() + "' --virtual-time-budget=10000";
}

// Checks `page` (a copy beside it gets the script, so relative image paths resolve as in the
// page), and writes `screenshot` (PNG) of the page itself.
inline PageCheck check_page_in_chromium(const std::filesystem::path& page,
                                        const std::filesystem::path& screenshot) {
  namespace fs = std::filesystem;
  PageCheck c;
  std::stringstream html;
  html << std::ifstream(page).rdbuf();
  std::string text = html.str();
  const auto end = text.rfind("</body>");
  text.insert(end == std::string::npos ? text.size() : end, kPageCheckScript);
  const fs::path probe = page.parent_path() / ("." + page.stem().string() + "-check.html");
  std::ofstream(probe) << text;

  const fs::path profile =
      fs::temp_directory_path() / ("vft-chromium-" + std::to_string(::getpid()));
  fs::remove_all(profile);
  const std::string flags = chromium_flags(profile);
  const auto dom =
      testing::run_command(std::string(kChromium) + " " + flags + " --dump-dom 'file://" +
                           fs::absolute(probe).string() + "' 2>&1");
  c.output = dom.output;
  const std::regex marker(
      R"(VFT-PAGE-CHECK images=(\d+) broken=(\d+) tables=(\d+) empty=(\d+) problems=\[([^\]]*)\] END)");
  std::smatch m;
  if (std::regex_search(dom.output, m, marker)) {
    c.ran = true;
    c.images = std::stoi(m[1]);
    c.broken_images = std::stoi(m[2]);
    c.tables = std::stoi(m[3]);
    c.empty_tables = std::stoi(m[4]);
    c.problems = m[5];
  }
  fs::remove_all(profile);
  fs::create_directories(screenshot.parent_path());
  const auto shot = testing::run_command(
      std::string(kChromium) + " " + flags +
      " --hide-scrollbars --window-size=1280,3000 --screenshot='" +
      fs::absolute(screenshot).string() + "' 'file://" + fs::absolute(page).string() + "' 2>&1");
  if (!fs::exists(screenshot)) c.output += "\nno screenshot: " + shot.output;
  fs::remove_all(profile);
  fs::remove(probe);
  return c;
}

}  // namespace vft::report_testing
