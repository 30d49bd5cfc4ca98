/// The checks of OFF and ASCII PLY files before assimp reads them (mesh_text_check.h).

#include "mesh_text_check.h"

#include <poinsot/geometry/error.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace poinsot {
namespace {

/// One line of the file without its line end, with its number (1-based, as an editor counts:
/// "\r\n", "\n" and a lone "\r" each end a line).
struct Text_line {
  std::string_view text;
  std::size_t number;
};

/// sets `words` to the words of `text` (separated by spaces and tabs, as assimp's SkipSpaces
/// does); one vector for every line, so that a big file costs no allocation per line.
void split_words(std::string_view text, std::vector<std::string_view>& words) {
  words.clear();
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    if (i > start) words.push_back(text.substr(start, i - start));
  }
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// returns whether `word` is a decimal number `[+-]digits[.digits][e[+-]digits]` (or `.5`,
/// `5.`): what assimp's fast_atoreal_move reads whole.
bool is_decimal(std::string_view word) {
  std::size_t i = 0;
  if (i < word.size() && (word[i] == '+' || word[i] == '-')) ++i;
  std::size_t digits = 0;
  for (; i < word.size() && is_digit(word[i]); ++i) ++digits;
  if (i < word.size() && word[i] == '.')
    for (++i; i < word.size() && is_digit(word[i]); ++i) ++digits;
  if (digits == 0) return false;
  if (i < word.size() && (word[i] == 'e' || word[i] == 'E')) {
    ++i;
    if (i < word.size() && (word[i] == '+' || word[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    for (; i < word.size() && is_digit(word[i]); ++i) ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == word.size();
}

/// returns the value of `word` when it is digits only and below 2^32 (assimp's strtoul10
/// reads digits only and wraps around above), or -1.
std::int64_t count_of(std::string_view word) {
  if (word.empty() || word.size() > 10) return -1;
  std::int64_t value = 0;
  for (const char c : word) {
    if (!is_digit(c)) return -1;
    value = 10 * value + (c - '0');
  }
  return value <= UINT32_MAX ? value : -1;
}

bool is_comment(std::string_view word) { return !word.empty() && word[0] == '#'; }

/// returns whether `line` holds nothing but spaces, tabs and a comment.
bool is_blank_or_comment(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return first == std::string_view::npos || line[first] == '#';
}

/// returns the start of `line` for a message: at most 60 bytes, bytes outside printable
/// ASCII as '?'.
std::string shown(std::string_view line) {
  std::string text;
  for (const char c : line.substr(0, 60)) {
    const auto byte = static_cast<unsigned char>(c);
    text += byte < 0x20 || byte >= 0x7f ? '?' : c;
  }
  return text + (line.size() > 60 ? "..." : "");
}

/// The lines of a text mesh file (OFF, or the body of an ASCII PLY), one at a time and checked as they come (so that the first
/// problem in the file is the one named), empty ones left out: assimp's GetNextLine skips runs
/// of line ends.
class Text_lines {
 public:
  /// reads `text` of file `path` in format `format` ("OFF", "PLY"), refusing lines of
  /// `longest` bytes or more.
  Text_lines(const std::string& path, const char* format, std::string_view text, std::size_t longest)
      : m_path(path), m_format(format), m_text(text), m_longest(longest) {}

  /// moves to the next line that is not empty; returns false at the end of the file.
  bool next() {
    while (m_position < m_text.size()) {
      const std::size_t start = m_position;
      while (m_position < m_text.size() && m_text[m_position] != '\n' && m_text[m_position] != '\r') ++m_position;
      const std::size_t end = m_position;
      const std::size_t number = m_number;
      if (m_position < m_text.size()) {
        if (m_text[m_position] == '\r' && m_position + 1 < m_text.size() && m_text[m_position + 1] == '\n') ++m_position;
        ++m_position;
        ++m_number;
      }
      if (end > start) {
        m_line = {m_text.substr(start, end - start), number};
        check_bytes();
        return true;
      }
    }
    return false;
  }

  /// moves to the next line that has words and is not a comment; returns false at the end.
  bool next_with_words() {
    while (next())
      if (!is_blank_or_comment(m_line.text)) return true;
    return false;
  }

  /// the line moved to last.
  const Text_line& line() const { return m_line; }

 private:
  /// throws `Error` when the line holds a control character other than tab, or is too long
  /// for assimp's line buffer.
  void check_bytes() const {
    for (std::size_t i = 0; i < m_line.text.size(); ++i) {
      const auto byte = static_cast<unsigned char>(m_line.text[i]);
      if ((byte < 0x20 && byte != '\t') || byte == 0x7f)
        throw Error(m_path + ": " + m_format + " line " + std::to_string(m_line.number) + ": control character (byte " +
                    std::to_string(byte) + ") at byte " + std::to_string(i + 1) + " of the line");
    }
    if (m_line.text.size() >= m_longest)
      throw Error(m_path + ": " + m_format + " line " + std::to_string(m_line.number) + " is " +
                  std::to_string(m_line.text.size()) + " bytes long (at most " + std::to_string(m_longest - 1) +
                  ": assimp's line buffer)");
  }

  const std::string& m_path;
  const char* m_format;
  std::string_view m_text;
  std::size_t m_longest;
  std::size_t m_position = 0;
  std::size_t m_number = 1;
  Text_line m_line{{}, 0};
};

/// returns whether `word` is an OFF header assimp reads as a plain surface: [ST][C][N]OFF.
bool is_surface_header(std::string_view word) {
  if (word.substr(0, 2) == "ST") word.remove_prefix(2);
  if (word.substr(0, 1) == "C") word.remove_prefix(1);
  if (word.substr(0, 1) == "N") word.remove_prefix(1);
  return word == "OFF";
}

}  // namespace

void check_off_text(const std::string& path, std::string_view text) {
  auto fail = [&](std::size_t number, const std::string& what) {
    throw Error(path + ": OFF line " + std::to_string(number) + ": " + what);
  };
  Text_lines lines(path, "OFF", text, 4096);
  std::vector<std::string_view> words;
  // the header, then the counts on its line or on the next line with words
  if (!lines.next_with_words()) throw Error(path + ": OFF file has no header (only blank or comment lines)");
  split_words(lines.line().text, words);
  const std::string_view header = words[0];
  if (!is_surface_header(header)) {
    if (header.find("OFF") != std::string_view::npos)
      fail(lines.line().number, "header '" + shown(header) + "' is not read (4OFF and nOFF are not supported)");
    fail(lines.line().number, "no OFF header (OFF, COFF, NOFF, CNOFF, STOFF...): '" + shown(lines.line().text) + "'");
  }
  words.erase(words.begin());
  if (words.empty() || is_comment(words[0])) {
    const std::size_t header_line = lines.line().number;
    if (!lines.next_with_words()) fail(header_line, "no vertex, face and edge counts after the header");
    split_words(lines.line().text, words);
  }
  const std::size_t counts_line = lines.line().number;
  const bool three_counts = (words.size() == 3 || (words.size() > 3 && is_comment(words[3]))) &&
                            count_of(words[0]) >= 0 && count_of(words[1]) >= 0 && count_of(words[2]) >= 0;
  if (!three_counts)
    fail(counts_line, "expected the vertex, face and edge counts (three whole numbers below 2^32): '" +
                          shown(lines.line().text) + "'");
  const std::int64_t vertices = count_of(words[0]);
  const std::int64_t faces = count_of(words[1]);
  if (vertices == 0) fail(counts_line, "the header declares no vertices");
  if (faces == 0) fail(counts_line, "the header declares no faces");
  // assimp reads the vertices from the first line after the counts that has words and is not
  // a comment, then one line per vertex and per face whatever they hold
  const std::string declared = " the header declares (line " + std::to_string(counts_line) + ")";
  for (std::int64_t v = 0; v < vertices; ++v) {
    if (!(v == 0 ? lines.next_with_words() : lines.next()))
      fail(lines.line().number,
           "the file ends after " + std::to_string(v) + " of the " + std::to_string(vertices) + " vertices" + declared);
    const Text_line& line = lines.line();
    split_words(line.text, words);
    if (words.size() < 3 || !is_decimal(words[0]) || !is_decimal(words[1]) || !is_decimal(words[2]))
      fail(line.number, "vertex " + std::to_string(v) + " does not start with three decimal coordinates: '" +
                            shown(line.text) + "'");
  }
  for (std::int64_t f = 0; f < faces; ++f) {
    if (!lines.next())
      fail(lines.line().number,
           "the file ends after " + std::to_string(f) + " of the " + std::to_string(faces) + " faces" + declared);
    const Text_line& line = lines.line();
    split_words(line.text, words);
    const auto face = [f] { return "face " + std::to_string(f); };
    const std::int64_t corners = words.empty() ? -1 : count_of(words[0]);
    if (corners < 0)
      fail(line.number, face() + " does not start with its number of corners: '" + shown(line.text) + "'");
    if (corners == 0 || corners > 9)
      fail(line.number, face() + " has " + std::to_string(corners) +
                            " corners (assimp 5.2 reads faces of 1 to 9 corners and drops others)");
    if (words.size() < static_cast<std::size_t>(corners) + 1)
      fail(line.number, face() + " declares " + std::to_string(corners) + " corners but lists " +
                            std::to_string(words.size() - 1) + " words: '" + shown(line.text) + "'");
    for (std::int64_t k = 1; k <= corners; ++k) {
      const std::int64_t index = count_of(words[k]);
      if (index < 0) fail(line.number, face() + " corner " + std::to_string(k) + " '" + shown(words[k]) +
                                           "' is not a vertex index (digits only)");
      if (index >= vertices)
        fail(line.number, face() + " corner " + std::to_string(k) + " is vertex " + std::to_string(index) +
                              " but the header declares " + std::to_string(vertices) + " vertices");
    }
    for (std::size_t k = corners + 1; k < words.size() && !is_comment(words[k]); ++k)
      if (!is_decimal(words[k]))
        fail(line.number, face() + " has '" + shown(words[k]) + "' after its " + std::to_string(corners) +
                              " corners (only numbers, a colour, or a # comment may follow)");
  }
  if (lines.next_with_words())
    fail(lines.line().number, "more lines than the " + std::to_string(vertices) + " vertices and " +
                                  std::to_string(faces) + " faces" + declared + ": '" + shown(lines.line().text) + "'");
}

/// One element of a PLY header: its name, count and whether each property is a list.
struct Ply_element {
  std::string name;
  std::int64_t count = 0;
  std::vector<bool> list;
};

void check_ply_ascii_body(const std::string& path, std::string_view text) {
  Text_lines lines(path, "PLY", text, std::string_view::npos);
  std::vector<std::string_view> words;
  if (!lines.next() || lines.line().text.substr(0, 3) != "ply") return;  // not PLY: assimp says so
  // the header (its lines' shapes were checked before: check_ply_header_line)
  std::vector<Ply_element> elements;
  bool ascii = false;
  bool ended = false;
  while (!ended && lines.next()) {
    split_words(lines.line().text, words);
    if (words.empty()) continue;
    if (words[0] == "end_header") ended = true;
    else if (words[0] == "format" && words.size() > 1) ascii = words[1] == "ascii";
    else if (words[0] == "element" && words.size() == 3) elements.push_back({std::string(words[1]), count_of(words[2]), {}});
    else if (words[0] == "property" && !elements.empty()) elements.back().list.push_back(words.size() == 5 && words[1] == "list");
  }
  if (!ended || !ascii) return;
  auto fail = [&](const std::string& what) {
    throw Error(path + ": PLY line " + std::to_string(lines.line().number) + ": " + what);
  };
  // one line per element, in the header's order: assimp reads a line for each
  for (const Ply_element& element : elements) {
    if (element.count < 0) fail("element '" + shown(element.name) + "' has a count assimp cannot read");
    for (std::int64_t i = 0; i < element.count; ++i) {
      const std::string which = "'" + shown(element.name) + "' " + std::to_string(i);
      if (!lines.next())
        fail("the file ends after " + std::to_string(i) + " of the " + std::to_string(element.count) + " '" +
             shown(element.name) + "' elements the header declares");
      if (element.list.empty()) continue;  // no property: assimp skips the line
      split_words(lines.line().text, words);
      std::size_t w = 0;
      for (std::size_t p = 0; p < element.list.size(); ++p) {
        // a list missing at the line's end is read as empty (assimp-testmodels' issue623.ply
        // has vertex lines without the list its header gives them)
        if (w == words.size() && element.list[p]) continue;
        if (w == words.size())
          fail(which + " has " + std::to_string(words.size()) + " values, fewer than its properties: '" +
               shown(lines.line().text) + "'");
        std::int64_t values = 1;
        if (element.list[p]) {
          values = count_of(words[w]);
          if (values < 0)
            fail(which + " property " + std::to_string(p) + " does not start with its number of values: '" +
                 shown(lines.line().text) + "'");
          ++w;
        }
        for (std::int64_t v = 0; v < values; ++v, ++w) {
          if (w == words.size())
            fail(which + " property " + std::to_string(p) + " declares " + std::to_string(values) +
                 " values, the line has fewer: '" + shown(lines.line().text) + "'");
          if (!is_decimal(words[w]))
            fail(which + " value '" + shown(words[w]) + "' is not a decimal number");
        }
      }
      if (w < words.size())
        fail(which + " has more values than its " + std::to_string(element.list.size()) + " properties: '" +
             shown(lines.line().text) + "'");
    }
  }
  if (lines.next_with_words())
    fail("more lines than the elements the header declares: '" + shown(lines.line().text) + "'");
}

}  // namespace poinsot

namespace poinsot {

void check_collada_index_lists(const std::string& path, std::string_view text) {
  auto line_of = [&](std::size_t offset) {
    std::size_t line = 1;
    for (std::size_t i = 0; i < offset; ++i) line += text[i] == '\n';
    return line;
  };
  auto is_index_text = [](char c) {
    return is_digit(c) || c == '+' || c == '-' || c == ' ' || c == '\t' || c == '\n' || c == '\r';
  };
  constexpr std::string_view cdata_open = "<![CDATA[", cdata_close = "]]>";
  // Only lists inside <mesh> and <vertex_weights> are assimp's indices: a <p> of an <extra>
  // technique is someone else's text.
  int inside = 0;
  for (std::size_t open = text.find('<'); open != std::string_view::npos; open = text.find('<', open + 1)) {
    if (text.substr(open, 4) == "<!--") {  // a comment: skipped whole
      open = text.find("-->", open + 4);
      if (open == std::string_view::npos) return;
      continue;
    }
    const bool closing = open + 1 < text.size() && text[open + 1] == '/';
    std::size_t end = open + 1 + closing;
    while (end < text.size() && text[end] != '>' && text[end] != '/' && text[end] != ' ' && text[end] != '\t' &&
           text[end] != '\n' && text[end] != '\r')
      ++end;
    const std::string_view name = text.substr(open + 1 + closing, end - open - 1 - closing);
    const std::size_t close = text.find('>', end);
    if (close == std::string_view::npos) return;  // cut off: assimp's XML parser refuses it
    const bool empty = text[close - 1] == '/';  // <p/>, <mesh/>
    if (name == "mesh" || name == "vertex_weights") {
      if (!empty) inside += closing ? -1 : 1;
      continue;
    }
    if (closing || empty || inside <= 0 || (name != "p" && name != "h" && name != "v" && name != "vcount")) continue;
    std::size_t first = close + 1, last = text.find('<', first);
    if (last == std::string_view::npos) last = text.size();
    if (text.substr(first, cdata_open.size()) == cdata_open) {
      first += cdata_open.size();
      last = std::min(text.find(cdata_close, first), text.size());
    }
    for (std::size_t i = first; i < last; ++i) {
      if (is_index_text(text[i])) continue;
      throw Error(path + ": Collada line " + std::to_string(line_of(i)) + ": <" + std::string(name) +
                  "> holds '" + shown(text.substr(i, 1)) + "' where only integers belong");
    }
  }
}

}  // namespace poinsot
