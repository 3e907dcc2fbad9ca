#include "eval/yaml_reader.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <yaml-cpp/depthguard.h>

#include "common/decimal_number.h"
#include "common/text_file.h"

namespace tiltwing {

namespace {
std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ScenarioError(where(node_) + ": " + (path_.empty() ? "the document" : "key '" + path_ + "'") +
                        ": expected a mapping of keys");
  }
  // yaml-cpp keeps duplicate keys silently; a scenario must not
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) throw ScenarioError(where(kv.first) + ": duplicate key '" + keyPath(k.c_str()) + "'");
  }
}

std::string YamlMap::where(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return file_;
  return file_ + ":" + std::to_string(m.line + 1);
}

std::string YamlMap::keyPath(const char* key) const {
  if (!key) return path_;
  return path_.empty() ? std::string(key) : path_ + "." + key;
}

const std::string& YamlMap::fileOf(const char* key) const {
  auto it = key ? origin_.find(key) : origin_.end();
  return it == origin_.end() ? file_ : it->second;
}

void YamlMap::fail(const char* key, const std::string& reason) const {
  const YAML::Node& c = node_;
  YAML::Node n = key && c[key] ? c[key] : c;
  const YAML::Mark m = n.Mark();
  const std::string& file = fileOf(key && c[key] ? key : nullptr);
  throw ScenarioError((m.line < 0 ? file : file + ":" + std::to_string(m.line + 1)) + ": key '" + keyPath(key) +
                      "': " + reason);
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.IsScalar() ? kv.first.Scalar() : std::string());
  return out;
}

bool YamlMap::has(const char* key) const {
  const YAML::Node& c = node_;
  return static_cast<bool>(c[key]);
}

bool YamlMap::isMap(const char* key) const {
  const YAML::Node& c = node_;
  return c[key] && c[key].IsMap();
}

std::vector<std::string> YamlMap::mergeIncludes(const char* key, const std::string& base_dir) {
  YAML::Node n = get(key);
  std::vector<std::string> paths;
  if (!n) return paths;
  std::vector<std::string> files;
  if (n.IsScalar()) {
    files.push_back(n.Scalar());
  } else if (n.IsSequence() && n.size() > 0) {
    for (const auto& e : n) {
      if (!e.IsScalar()) fail(key, "expected a file name or a list of file names");
      files.push_back(e.Scalar());
    }
  } else {
    fail(key, "expected a file name or a non-empty list of file names");
  }
  if (files.size() > kMaxIncludes) {
    fail(key, std::to_string(files.size()) + " included files; at most " + std::to_string(kMaxIncludes));
  }
  const std::string include_line = where(n);
  for (const std::string& name : files) {
    const std::string path = name.empty() || name[0] == '/' || base_dir.empty() ? name : base_dir + "/" + name;
    // a regular file only (/dev/zero or a FIFO would hang the reader), of a bounded size
    std::string text;
    const TextFileStatus st = readTextFile(path, kMaxYamlFileBytes, &text);
    if (st == TextFileStatus::Missing || st == TextFileStatus::ReadFailed) {
      fail(key, "cannot open included file '" + path + "'");
    }
    if (st != TextFileStatus::Ok) fail(key, "included file '" + path + "' " + describe(st, kMaxYamlFileBytes));
    const YAML::Node inc = parseYamlText(text, path);
    if (!inc || inc.IsNull()) fail(key, "included file '" + path + "' is empty");
    YamlMap checked(inc, path, "");  // a mapping without duplicate keys
    for (const auto& kv : inc) {
      const std::string k = kv.first.Scalar();
      const std::string at = path + ":" + std::to_string(kv.first.Mark().line + 1);
      if (k == key) throw ScenarioError(at + ": an included file cannot include others");
      if (!kv.second.IsMap()) {
        throw ScenarioError(at + ": key '" + k + "': an included file holds sections (mappings) only");
      }
      const YAML::Node& c = node_;
      if (c[k]) {
        const std::string other = fileOf(k.c_str()) + ":" + std::to_string(c[k].Mark().line + 1);
        throw ScenarioError(at + ": section '" + k + "' is also given in " + other + " (included from " +
                            include_line + "); give it once");
      }
      node_[k] = kv.second;
      origin_[k] = path;
    }
    paths.push_back(path);
  }
  return paths;
}

YAML::Node YamlMap::get(const char* key) {
  used_.insert(key);
  const YAML::Node& c = node_;  // const access never inserts
  YAML::Node n = c[key];
  if (n && n.IsNull()) fail(key, "has no value");
  return n;
}

double YamlMap::toNumber(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) throw ScenarioError(where(n) + ": key '" + key + "': expected a number");
  const std::string& s = n.Scalar();
  double v = 0;
  switch (parseDecimal(s, &v)) {
    case DecimalStatus::Ok:
      return v;
    case DecimalStatus::NonFinite:
      throw ScenarioError(where(n) + ": key '" + key + "': must be a finite number, got '" + s +
                          "' (NaN and infinity are not allowed)");
    case DecimalStatus::OutOfRange:
      throw ScenarioError(where(n) + ": key '" + key + "': the number '" + s + "' is out of the range of a double");
    case DecimalStatus::Syntax:
      break;
  }
  // YAML 1.2 would also read 0x1A, 0o17 or 1_000 as numbers; a scenario takes plain decimals only
  throw ScenarioError(where(n) + ": key '" + key + "': expected a number, got '" + s +
                      "' (plain decimals only, like 12, -0.5 or 1e-3)");
}

double YamlMap::number(const char* key, double def, double lo, double hi) {
  YAML::Node n = get(key);
  if (!n) return def;
  const double v = toNumber(n, keyPath(key));
  if (v < lo || v > hi) fail(key, "value " + fmt(v) + " is outside [" + fmt(lo) + ", " + fmt(hi) + "]");
  return v;
}

double YamlMap::requireNumber(const char* key, double lo, double hi) {
  if (!has(key)) fail(nullptr, "missing required key '" + keyPath(key) + "'");
  return number(key, 0, lo, hi);
}

long YamlMap::integer(const char* key, long def, long lo, long hi) {
  YAML::Node n = get(key);
  if (!n) return def;
  const double v = toNumber(n, keyPath(key));
  if (v != std::floor(v) || std::fabs(v) > 9e15) fail(key, "expected a whole number, got " + n.Scalar());
  if (v < lo || v > hi) {
    fail(key, "value " + n.Scalar() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<long>(v);
}

bool YamlMap::boolean(const char* key, bool def) {
  YAML::Node n = get(key);
  if (!n) return def;
  if (!n.IsScalar()) fail(key, "expected true or false");
  const std::string& s = n.Scalar();
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  fail(key, "expected true or false, got '" + s + "'");
}

std::string YamlMap::string(const char* key, const std::string& def, std::initializer_list<const char*> options) {
  YAML::Node n = get(key);
  if (!n) return def;
  if (!n.IsScalar()) fail(key, "expected a string");
  const std::string s = n.Scalar();
  if (options.size() == 0) return s;
  std::string list;
  for (const char* o : options) {
    if (s == o) return s;
    list += (list.empty() ? "" : ", ") + std::string(o);
  }
  fail(key, "unknown value '" + s + "' (expected one of: " + list + ")");
}

std::string YamlMap::requireString(const char* key, std::initializer_list<const char*> options) {
  if (!has(key)) fail(nullptr, "missing required key '" + keyPath(key) + "'");
  return string(key, "", options);
}

std::vector<double> YamlMap::numbers(const char* key, std::vector<double> def, size_t size, double lo, double hi) {
  YAML::Node n = get(key);
  if (!n) return def;
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  requireListLength(key, n);
  if (size ? n.size() != size : n.size() == 0) {
    fail(key, size ? "expected " + std::to_string(size) + " numbers, got " + std::to_string(n.size())
                   : std::string("expected a non-empty list"));
  }
  std::vector<double> out;
  for (const auto& e : n) {
    const double v = toNumber(e, keyPath(key));
    if (v < lo || v > hi) fail(key, "value " + fmt(v) + " is outside [" + fmt(lo) + ", " + fmt(hi) + "]");
    out.push_back(v);
  }
  return out;
}

std::vector<std::vector<double>> YamlMap::numberTable(const char* key, size_t size, double lo, double hi) {
  YAML::Node n = get(key);
  std::vector<std::vector<double>> out;
  if (!n) return out;
  if (!n.IsSequence() || n.size() == 0) fail(key, "expected a non-empty list of [" + std::to_string(size) + " numbers]");
  requireListLength(key, n);
  for (const auto& row : n) {
    if (!row.IsSequence() || row.size() != size) {
      throw ScenarioError(where(row) + ": key '" + keyPath(key) + "': each entry must be a list of " +
                          std::to_string(size) + " numbers");
    }
    std::vector<double> r;
    for (const auto& e : row) {
      const double v = toNumber(e, keyPath(key));
      if (v < lo || v > hi) {
        throw ScenarioError(where(e) + ": key '" + keyPath(key) + "': value " + fmt(v) + " is outside [" + fmt(lo) +
                            ", " + fmt(hi) + "]");
      }
      r.push_back(v);
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<LocatedString> YamlMap::stringList(const char* key) {
  YAML::Node n = get(key);
  std::vector<LocatedString> out;
  if (!n) return out;
  if (!n.IsSequence()) fail(key, "expected a list");
  requireListLength(key, n);
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      throw ScenarioError(where(n[i]) + ": key '" + keyPath(key) + "[" + std::to_string(i) + "]': expected a string");
    }
    out.push_back({n[i].Scalar(), where(n[i])});
  }
  return out;
}

std::optional<YamlMap> YamlMap::map(const char* key) {
  YAML::Node n = get(key);
  if (!n) return std::nullopt;
  if (!n.IsMap()) fail(key, "expected a mapping of keys");
  return YamlMap(n, fileOf(key), keyPath(key));
}

YamlMap YamlMap::requireMap(const char* key) {
  if (!has(key)) fail(nullptr, "missing required section '" + keyPath(key) + "'");
  return *map(key);
}

std::vector<YamlMap> YamlMap::mapList(const char* key) {
  YAML::Node n = get(key);
  std::vector<YamlMap> out;
  if (!n) return out;
  if (!n.IsSequence()) fail(key, "expected a list");
  requireListLength(key, n);
  for (size_t i = 0; i < n.size(); ++i) {
    out.emplace_back(n[i], fileOf(key), keyPath(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!used_.count(k)) {
      throw ScenarioError(where(kv.first) + ": unknown key '" + keyPath(k.c_str()) + "'");
    }
  }
}

namespace {

bool blankAt(const std::string& line, size_t i) { return i >= line.size() || line[i] == ' ' || line[i] == '\t'; }

// yaml-cpp 0.7 never returns (it allocates nodes until memory runs out) when a ',' stands where a
// block-level token starts (",a: b", "- a\n,", "&x ,") or after a quoted scalar outside a flow
// collection ("'x',", "'' '''',", "'x'\n  ,"), and after a tag with a non-ASCII character followed by
// an explicit key ("!\xff\n? "). Such text is a syntax error in YAML anyway: at block level only ':' or
// a comment may follow a quoted scalar on its line, and a tag holds URI characters (ASCII) only. A
// block-level explicit key ('? ') is valid YAML but loops yaml-cpp after a root scalar with a tag or
// anchor ("!x a\n? "); a scenario's keys are plain names, so it is refused too. The text is scanned for
// these first; quoted scalars, comments, flow collections, block scalars (| >) and
// plain scalars continued on a more indented line are skipped. Returns false with the first such token
// in `found`.
struct StrayToken {
  enum Kind { Comma, AfterQuote, TagCharacter, ExplicitKey, CommaAfterComment };
  int line = 0, column = 0;  // 1-based
  char c = 0;
  Kind kind = Comma;
};

bool findStrayToken(const std::string& text, StrayToken* found) {
  std::istringstream in(text);
  std::string line;
  int depth = 0;             // inside [ ] and { }
  char quote = 0;            // inside a quoted scalar (which may span lines)
  int block_parent = -1;     // inside a block scalar: its lines are indented deeper than this
  bool plain_open = false;   // the previous line ended inside a plain scalar
  bool after_comment = false;  // the previous non-blank line ended in a comment
  bool flow_start = false;   // inside [ ] or { }: a token may start here (a quote opens only there)
  bool flow_quoted = false;  // inside [ ] or { }: a quoted scalar has just closed (JSON-like "a":b)
  for (int l = 1; std::getline(in, line); ++l) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF line ends
    bool after_quote = false;  // a quoted scalar at block level has closed on this line
    bool commented = false;    // the line ends in a comment, which ends a plain scalar too
    size_t indent = 0;
    while (indent < line.size() && line[indent] == ' ') ++indent;
    const bool blank = indent == line.size();
    if (block_parent >= 0) {
      if (blank || static_cast<int>(indent) > block_parent) continue;
      block_parent = -1;
    }
    bool token_start = !(plain_open && indent > 0 && depth == 0 && quote == 0);
    if (blank) continue;
    // a ',' that opens the line after a comment: yaml-cpp may see the line above as a plain scalar where
    // this scan sees a flow collection ("l\n[ #\n,", found by the fuzzer, looped); refused at any depth
    if (after_comment && quote == 0 && line[indent] == ',') {
      found->line = l;
      found->column = static_cast<int>(indent) + 1;
      found->c = ',';
      found->kind = StrayToken::CommaAfterComment;
      return false;
    }
    auto stray = [&](size_t i, StrayToken::Kind kind) {
      found->line = l;
      found->column = static_cast<int>(i) + 1;
      found->c = line[i];
      found->kind = kind;
      return false;
    };
    auto closeQuote = [&]() {
      quote = 0;
      token_start = false;
      after_quote = depth == 0;
      flow_quoted = depth > 0;
      flow_start = false;
    };
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quote == '\'') {
        if (c == '\'') {
          if (i + 1 < line.size() && line[i + 1] == '\'') ++i;
          else closeQuote();
        }
        continue;
      }
      if (quote == '"') {
        if (c == '\\') ++i;
        else if (c == '"') closeQuote();
        continue;
      }
      if (c == ' ' || c == '\t') continue;
      if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
        commented = true;
        break;
      }
      if (after_quote) {
        if (c != ':') return stray(i, StrayToken::AfterQuote);
        after_quote = false;  // a quoted key: its value follows
      }
      if (depth > 0) {
        const bool quoted_before = flow_quoted;
        flow_quoted = false;
        if (c == '[' || c == '{') {
          ++depth;
          flow_start = true;
        } else if (c == ']' || c == '}') {
          --depth;
          token_start = true;
          flow_start = false;
        } else if (c == ',') {
          flow_start = true;
        } else if ((c == ':' || c == '?') && (blankAt(line, i + 1) || (c == ':' && quoted_before))) {
          flow_start = true;
        } else if ((c == '"' || c == '\'') && flow_start) {
          quote = c;
        } else {
          flow_start = false;  // inside a plain scalar: a quote here is part of it (pilot's)
        }
        continue;
      }
      if (!token_start) {
        if (c == ':' && blankAt(line, i + 1)) token_start = true;
        continue;
      }
      if (c == ',') return stray(i, StrayToken::Comma);
      if (c == '[' || c == '{') {
        ++depth;
        flow_start = true;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if ((c == '-' || c == '?' || c == ':') && blankAt(line, i + 1)) {
        if (c == '?') return stray(i, StrayToken::ExplicitKey);
        // an indicator: a token starts after it
      } else if (i == 0 && (line.compare(0, 3, "---") == 0 || line.compare(0, 3, "...") == 0) && blankAt(line, 3)) {
        i += 2;
      } else if (c == '&' || c == '!' || c == '*') {
        // an anchor, tag or alias, after which a token may follow. It ends at a blank or a flow
        // indicator (a verbatim tag !<...> at its '>'), so a comma right after it is caught
        if (c == '!' && i + 1 < line.size() && line[i + 1] == '<') {
          while (i + 1 < line.size() && line[i] != '>') ++i;
        } else {
          while (!blankAt(line, i + 1) && std::strchr(",[]{}", line[i + 1]) == nullptr) {
            ++i;
            if (c == '!' && static_cast<unsigned char>(line[i]) >= 0x80) return stray(i, StrayToken::TagCharacter);
          }
        }
      } else if (c == '|' || c == '>') {
        block_parent = static_cast<int>(indent);
        break;
      } else if (c == '%' && i == 0) {
        break;  // a directive
      } else {
        token_start = false;  // a plain scalar
      }
    }
    // a line that ended with a quoted scalar or a comment leaves no plain scalar open: the next line
    // starts a token ("a #" then an indented ',' looped yaml-cpp too)
    plain_open = depth == 0 && quote == 0 && !token_start && block_parent < 0 && !after_quote && !commented;
    after_comment = commented;
  }
  return true;
}

}  // namespace

YAML::Node parseYamlText(const std::string& text, const std::string& file) {
  // YAML's character set has no C0 control characters but tab, line feed and carriage return, and no DEL;
  // yaml-cpp 0.7 skips a NUL where a token starts, so "\0," reached the endless ',' above
  int line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char b = static_cast<unsigned char>(text[i]);
    if (b == '\n') {
      ++line;
      line_start = i + 1;
    } else if ((b < 0x20 && b != '\t' && b != '\r') || b == 0x7f) {
      throw ScenarioError(file + ":" + std::to_string(line) + ": YAML syntax error: control character (byte " +
                          std::to_string(b) + ") at column " + std::to_string(i - line_start + 1) +
                          "; YAML allows only tab, line feed and carriage return");
    }
  }
  StrayToken stray;
  if (!findStrayToken(text, &stray)) {
    const std::string col = " at column " + std::to_string(stray.column);
    std::string what;
    switch (stray.kind) {
      case StrayToken::Comma:
        what = "','" + col + " outside a flow collection ([...] or {...}); quote a value that starts with a comma";
        break;
      case StrayToken::CommaAfterComment:
        what = "','" + col + " opens the line after a comment; put the comma before the comment";
        break;
      case StrayToken::ExplicitKey:
        what = "an explicit key ('? ')" + col + "; scenario keys are plain names: write 'key: value'";
        break;
      case StrayToken::TagCharacter:
        what = "a non-ASCII byte in the tag ('!...')" + col + "; a tag holds URI characters only (ASCII, others %-escaped)";
        break;
      case StrayToken::AfterQuote: {
        const unsigned char b = static_cast<unsigned char>(stray.c);
        what = (std::isprint(b) ? "'" + std::string(1, stray.c) + "'" : "byte " + std::to_string(b)) + col +
               " after a quoted scalar; outside [...] and {...} only ':' or a comment may follow one on its line";
        break;
      }
    }
    throw ScenarioError(file + ":" + std::to_string(stray.line) + ": YAML syntax error: " + what);
  }
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this one is "bad file"
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML nests too deeply (" + std::to_string(e.depth()) +
                        " levels of lists and mappings reached the parser's limit); a scenario needs a few");
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (docs.size() > 1) {
    const YAML::Mark m = docs[1].Mark();
    throw ScenarioError(file + (m.line < 0 ? "" : ":" + std::to_string(m.line + 1)) + ": the file holds " +
                        std::to_string(docs.size()) +
                        " YAML documents (separated by '---'); a scenario is one document");
  }
  return docs.empty() ? YAML::Node() : docs[0];
}

YAML::Node loadYamlFile(const std::string& file, const std::string& what) {
  std::string text;
  const TextFileStatus st = readTextFile(file, kMaxYamlFileBytes, &text);
  if (st != TextFileStatus::Ok) throw ScenarioError(file + ": " + what + " " + describe(st, kMaxYamlFileBytes));
  return parseYamlText(text, file);
}

void YamlMap::requireListLength(const char* key, const YAML::Node& list) const {
  if (list.size() > kMaxListLength) {
    fail(key, "a list of " + std::to_string(list.size()) + " entries; at most " + std::to_string(kMaxListLength) +
                  " are supported");
  }
}

}  // namespace tiltwing
