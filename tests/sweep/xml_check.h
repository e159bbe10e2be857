// A small XML well-formedness check for the SVG tests: balanced tags,
// quoted attributes, only the five predefined entities.
#pragma once

#include <string>
#include <vector>

namespace antsar::sweep::testing {

// "" if well formed, else the first problem.
inline std::string xml_problem(const std::string& s) {
  std::vector<std::string> stack;
  size_t i = 0;
  if (s.rfind("<?xml", 0) == 0) {
    i = s.find("?>");
    if (i == std::string::npos) return "unterminated declaration";
    i += 2;
  }
  bool root_seen = false;
  while (i < s.size()) {
    if (s[i] == '&') {
      size_t semi = s.find(';', i);
      if (semi == std::string::npos) return "bare &";
      std::string ent = s.substr(i, semi - i + 1);
      if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&apos;")
        return "unknown entity " + ent;
      i = semi + 1;
      continue;
    }
    if (s[i] == '>') return "stray > at " + std::to_string(i);
    if (s[i] != '<') {
      if (stack.empty() && s[i] != '\n' && s[i] != ' ') return "text outside the root";
      ++i;
      continue;
    }
    size_t end = i + 1;
    char quote = 0;
    while (end < s.size() && (quote || s[end] != '>')) {
      if (quote && s[end] == quote) quote = 0;
      else if (!quote && (s[end] == '"' || s[end] == '\'')) quote = s[end];
      else if (!quote && s[end] == '<') return "< inside a tag at " + std::to_string(end);
      ++end;
    }
    if (end >= s.size()) return "unterminated tag";
    std::string tag = s.substr(i + 1, end - i - 1);
    if (tag.empty()) return "empty tag";
    if (tag[0] == '/') {
      std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) return "mismatched </" + name + ">";
      stack.pop_back();
    } else {
      bool self = tag.back() == '/';
      std::string name = tag.substr(0, tag.find_first_of(" /\n\t"));
      if (stack.empty()) {
        if (root_seen) return "two roots";
        root_seen = true;
      }
      if (!self) stack.push_back(name);
    }
    i = end + 1;
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  if (!root_seen) return "no root";
  return "";
}

}  // namespace antsar::sweep::testing
