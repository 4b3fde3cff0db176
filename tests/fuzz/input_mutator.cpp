#include "input_mutator.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace mesofrac::fuzz {

namespace {

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

}  // namespace

const std::vector<std::string>& InputMutator::valueTokens() {
  static const std::vector<std::string> tokens = {
      "0", "-1", "1", "2", "1e308", "-1e308", "1e-320", "1e999", "nan", ".nan", ".inf", "-.inf", "inf", "2147483647",
      "2147483648", "-2147483649", "9223372036854775808", "''", "\"\"", "[]", "[1]", "[1, 2, 3]", "[0, 0, 0]",
      "[1e308, -1, 0]", "[-1, -1, -1]", "[a, b]", "[[1]]", "{}", "{a: 1}", "true", "false", "~", "null", "|", ">",
      "&anchor", "*anchor", "!!str 1", "!!binary AAAA", "\"\\x00\"", "\"\\u202e\"", "\"\\t\\n\"", std::string(1000, 'a'),
      "/dev/zero", "/dev/null", "/dev/stdin", ".", "/", "no_such_file.yaml", "no_such_dir/out.h5", "../", "0x10",
      "1_000", "+1", "01", "1.", ".5", "-0", "1,5", "3 4", "'#'", "# comment", "- x", ": :", "\"", "'", "[", "{",
      "0.1e-3", "12 # comment", "Da", "Ce", "Aa", "Hoover", "CMOD", "Tangent", "Secant", "run", "study", "field",
      "mesh", "identify", "calibrate"};
  return tokens;
}

InputMutator::InputMutator(std::vector<std::string> corpus, std::vector<std::string> keys, unsigned seed)
    : corpus_(std::move(corpus)), pool_(corpus_), keys_(std::move(keys)), random_(seed) {
  if (corpus_.empty()) corpus_.push_back("mesofrac:\n  Job: field\n");
  if (pool_.empty()) pool_ = corpus_;
  if (keys_.empty()) keys_.push_back("mesofrac");
}

void InputMutator::keep(const std::string& text) {
  if (pool_.size() < 4000) pool_.push_back(text);
}

std::string InputMutator::next() {
  std::string text = pick(pool_);
  const std::size_t count = 1 + below(4);
  for (std::size_t k = 0; k < count; ++k) text = mutate(std::move(text));
  return text;
}

std::string InputMutator::mutate(std::string text) {
  std::vector<std::string> lines = linesOf(text);
  const std::size_t line = below(lines.size());
  switch (below(13)) {
    case 0:  // a byte replaced by any byte
      if (!text.empty()) text[below(text.size())] = static_cast<char>(below(256));
      return text;
    case 1: {  // a span deleted
      if (text.empty()) return text;
      const std::size_t at = below(text.size());
      return text.erase(at, 1 + below(16));
    }
    case 2:  // a token inserted anywhere
      return text.insert(below(text.size() + 1), below(2) ? pick(valueTokens()) : pick(keys_));
    case 3: {  // a value replaced
      if (lines.empty()) return text;
      const auto colon = lines[line].find(':');
      if (colon == std::string::npos) return text;
      lines[line] = lines[line].substr(0, colon + 1) + " " + pick(valueTokens());
      return joined(lines);
    }
    case 4:  // a line repeated (a duplicate key)
      if (!lines.empty()) lines.insert(lines.begin() + static_cast<long>(line), lines[line]);
      return joined(lines);
    case 5:  // a line dropped (a missing key, an orphaned block)
      if (!lines.empty()) lines.erase(lines.begin() + static_cast<long>(line));
      return joined(lines);
    case 6: {  // indentation changed
      if (lines.empty()) return text;
      std::string& l = lines[line];
      if (below(2) && l.size() >= 2 && l.compare(0, 2, "  ") == 0) l.erase(0, 2);
      else l.insert(0, below(4) ? "  " : "\t");
      return joined(lines);
    }
    case 7: {  // a key line added at some depth
      const std::string indent(2 * below(4), ' ');
      lines.insert(lines.begin() + static_cast<long>(below(lines.size() + 1)),
                   indent + pick(keys_) + ":" + (below(3) ? " " + pick(valueTokens()) : std::string()));
      return joined(lines);
    }
    case 8: {  // a block from another corpus file spliced in
      const std::vector<std::string> other = linesOf(pick(corpus_));
      if (other.empty()) return text;
      const std::size_t from = below(other.size()), n = 1 + below(std::min<std::size_t>(8, other.size() - from));
      lines.insert(lines.begin() + static_cast<long>(below(lines.size() + 1)), other.begin() + static_cast<long>(from),
                   other.begin() + static_cast<long>(from + n));
      return joined(lines);
    }
    case 9:  // truncated
      return text.substr(0, below(text.size() + 1));
    case 10: {  // a key renamed to another schema key (a key in the wrong block)
      if (lines.empty()) return text;
      std::string& l = lines[line];
      const auto start = l.find_first_not_of(' '), colon = l.find(':');
      if (start == std::string::npos || colon == std::string::npos || colon < start) return text;
      l = l.substr(0, start) + pick(keys_) + l.substr(colon);
      return joined(lines);
    }
    case 11: {  // a word (a list element, a file name, a choice) replaced by a token
      const auto isWord = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '/' || c == '-'; };
      std::size_t at = below(text.size() + 1);
      while (at < text.size() && !isWord(text[at])) ++at;
      std::size_t end = at;
      while (end < text.size() && isWord(text[end])) ++end;
      return end > at ? text.replace(at, end - at, pick(valueTokens())) : text;
    }
    default: {  // a number nudged (bounds: 0, negative, just over a limit)
      const auto digit = text.find_first_of("0123456789", below(text.size() + 1));
      if (digit == std::string::npos) return text;
      text[digit] = static_cast<char>('0' + below(10));
      if (below(3) == 0) text.insert(digit, "-");
      return text;
    }
  }
}

}  // namespace mesofrac::fuzz
