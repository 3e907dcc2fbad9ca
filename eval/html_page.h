// The frame of the self-contained report pages (report.html of `tiltwing run` and `tiltwing batch`):
// the document head with the shared style sheet, the versions line, and the closing with the chart
// script. Nothing on a page is fetched: style, script, data and video are all inline.
#pragma once

#include <string>

namespace tiltwing {

/// "<!DOCTYPE html>" up to and including "<body>", titled "tiltwing: `title`" (escaped here).
std::string htmlPageStart(const std::string& title);

/// The versions as `tiltwing --version` prints them, one line each, joined with commas (not escaped).
std::string versionsLine();

/// The chart script (eval/svg_chart.h) and "</body></html>".
std::string htmlPageEnd();

}  // namespace tiltwing
