// harness/json.hpp — a small deterministic JSON writer: fixed key order, every double written as the shortest
// decimal that round-trips (no library writes fcv's documents byte for byte in this order and format; the shapes are
// docs/cli.md's contracts).
#pragma once
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace fcv {

class Json {
 public:
  void begin_object() { sep(); out_ += '{'; first_.push_back(true); }
  void end_object() { out_ += '}'; first_.pop_back(); }
  void begin_array() { sep(); out_ += '['; first_.push_back(true); }
  void end_array() { out_ += ']'; first_.pop_back(); }
  void key(const std::string& k) { sep(); str_raw(k); out_ += ':'; pending_value_ = true; }
  void value(const std::string& s) { sep(); str_raw(s); }
  void value(const char* s) { value(std::string(s)); }
  void value(std::uint64_t v) { sep(); out_ += std::to_string(v); }
  void value(int v) { sep(); out_ += std::to_string(v); }
  void value(bool b) { sep(); out_ += b ? "true" : "false"; }
  // The shortest decimal that reads back as the same double (std::to_chars): every number round-trips. JSON has no
  // infinities or NaN; they are written as null.
  void value(double d) {
    sep();
    if (!std::isfinite(d)) {
      out_ += "null";
      return;
    }
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    out_.append(buf, r.ptr);
  }
  void null() { sep(); out_ += "null"; }
  void raw(const std::string& json_value) { sep(); out_ += json_value; }  // an already-written value
  template <class T>
  void field(const std::string& k, const T& v) { key(k); value(v); }
  const std::string& str() const { return out_; }
  // s as a JSON string literal, quotes included (for documents streamed by hand, as the certificates file).
  static std::string quote(const std::string& s) {
    Json j;
    j.str_raw(s);
    return j.out_;
  }

 private:
  void sep() {
    if (pending_value_) { pending_value_ = false; return; }
    if (!first_.empty()) {
      if (!first_.back()) out_ += ',';
      first_.back() = false;
    }
  }
  void str_raw(const std::string& s) {
    out_ += '"';
    for (unsigned char c : s) {
      if (c == '"' || c == '\\') { out_ += '\\'; out_ += static_cast<char>(c); }
      else if (c < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); out_ += b; }
      else out_ += static_cast<char>(c);
    }
    out_ += '"';
  }
  std::string out_;
  std::vector<bool> first_;
  bool pending_value_ = false;
};

}  // namespace fcv
