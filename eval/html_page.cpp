#include "eval/html_page.h"

#include <sstream>

#include "common/xml_escape.h"
#include "eval/svg_chart.h"
#include "eval/versions.h"

namespace tiltwing {
namespace {

const char* pageStyle() {
  return R"CSS(
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em auto; max-width: 1200px; color: #222; padding: 0 1em; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { font-size: 1.2em; margin-top: 1.4em; }
.sub { color: #666; margin-top: 0; }
.verdict { padding: 0.1em 0.6em; border-radius: 4px; color: #fff; font-size: 0.9em; }
.verdict.pass, tr.pass td:first-child, td.pass { background: #2e7d32; color: #fff; }
.verdict.fail, tr.fail td:first-child, td.fail { background: #c62828; color: #fff; }
table { border-collapse: collapse; margin: 0.5em 1.5em 0.5em 0; vertical-align: top; }
td, th { border: 1px solid #ddd; padding: 0.2em 0.5em; text-align: left; font-variant-numeric: tabular-nums; }
th { background: #f4f4f4; font-weight: 600; } caption { text-align: left; font-weight: 600; padding: 0.3em 0; }
table.metrics { display: inline-table; }
video { max-width: 100%; background: #000; }
.charts { display: flex; flex-wrap: wrap; gap: 0.5em 1.5em; }
/* the SVG's width: a long caption wraps instead of widening its figure out of the two-column layout */
figure.chart { margin: 0; width: 560px; }
figcaption { font-weight: 600; } .key { font-weight: normal; margin-left: 0.8em; }
.key.mark { color: #777; }
svg.frame text { font-size: 11px; fill: #444; } .ytick { text-anchor: end; } .xtick, .xlabel { text-anchor: middle; }
.area { fill: #fff; stroke: #bbb; } .grid { stroke: #eee; }
.line { fill: none; stroke-width: 1.6; vector-effect: non-scaling-stroke; }
.mark { stroke: #777; stroke-width: 1; stroke-dasharray: 3 3; vector-effect: non-scaling-stroke; }
.cursor { stroke: #888; stroke-width: 1; vector-effect: non-scaling-stroke; display: none; }
.selection { fill: rgba(31, 95, 168, 0.15); display: none; }
svg.plot { cursor: crosshair; }
.readout { font-size: 12px; color: #333; min-height: 1.4em; white-space: pre; }
code { background: #f4f4f4; padding: 0 0.2em; }
)CSS";
}

}  // namespace

std::string htmlPageStart(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>tiltwing: " + escapeXml(title) +
         "</title>\n<style>" + pageStyle() + "</style>\n</head>\n<body>\n";
}

std::string versionsLine() {
  std::istringstream lines(versionText());
  std::string versions, line;
  while (std::getline(lines, line)) versions += (versions.empty() ? "" : ", ") + line;
  return versions;
}

std::string htmlPageEnd() { return std::string("<script>") + chartScript() + "</script>\n</body>\n</html>\n"; }

}  // namespace tiltwing
