// Text for XML and HTML documents (the JUnit report, the run's report page).
#pragma once

#include <string>

namespace tiltwing {

/// `s` with markup characters as entities, newlines and tabs as character references, and the other
/// control characters (which XML 1.0 cannot carry) as '?'; safe in text and in quoted attributes.
std::string escapeXml(const std::string& s);

}  // namespace tiltwing
