// fuzz/fuzz_contacts_parser.cpp — libFuzzer target: any bytes → the contacts reader either accepts them or reports
// FILE:LINE with a message; never a crash, a leak or undefined behaviour (built with address and undefined
// sanitizers). An accepted file must survive a write/read round trip unchanged.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "model/contacts_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const fcv::ContactSet cs = fcv::parse_contacts(text, "fuzz.contacts");
    const std::string once = fcv::format_contacts(cs);
    const fcv::ContactSet back = fcv::parse_contacts(once, "roundtrip.contacts");
    if (fcv::format_contacts(back) != once) std::abort();  // the writer and the reader disagree: a bug
  } catch (const fcv::InputError& e) {
    if (e.line() < 1 || e.message().empty()) std::abort();  // every defect names its line
  }
  return 0;
}
