// report/thesis_numbers.hpp — the papers' published numbers the report prints beside ours: thesis ch. IV,
// Tables 4.1–4.3 (their object letters; "-" in the tables is printed as 0 faults, an empty cell as null), and seed
// 000's Table 1. The papers' own samples and objects are not available: ours differ.
#pragma once
#include <map>
#include <string>

namespace fcv::report {

struct Thesis {
  const char* letter;
  long grasps;
  const char* nscal;  // fault ratio %, as printed
  const char* naive;
  const char* qd;
  const char* nscal_seconds;
  const char* naive_ratio;  // running-time ratio naive / NSC-AL, %
  const char* qd_ratio;
};

// The corpus object whose row is the thesis' Table 4.3 (Fig. 4.5), not Table 4.2.
inline const std::string kTiltedObject = "rectangle-tilted";

inline const Thesis* thesis_row(const std::string& object) {
  static const std::map<std::string, Thesis> t = {
      {"circle", {"(a)", 8199395, "0.330", "-", "0.099", "19.65", "1,139", "10,146"}},
      {"donut", {"(c)", 8247103, "0.309", "-", "0.00024", "19.53", "1,147", "10,268"}},
      {"hexagon", {"(h)", 5402545, "0.980", "1.009", "0.140", "16.57", "1,317", "8,753"}},
      {"rectangle", {"(i)", 3036240, "0.121", "", "0.00006", "11.65", "1,799", "11,773"}},
      {"rectangle-tilted", {"(j)", 974340, "2.50", "3.03", "0.33", "", "", ""}},
  };
  auto it = t.find(object);
  return it == t.end() ? nullptr : &it->second;
}

// Seed 000, Table 1 as published (Pentium 4 3.0 GHz; Han et al.'s LMI test through maxdet; 100 contacts, all
// C(100,4) = 3,921,225 grasps per object). The paper's objects (a)–(f) of its Fig. 13 are not named in the text,
// except (c) "the complex object" and (f) "the circular object": ours are not the same objects.
struct PaperRow {
  const char *obj, *unfiltered, *filtered, *speedup, *solutions, *fp, *specificity;
};
inline constexpr PaperRow kPaperTable1[] = {
    {"(a)", "15,486.24", "709.62", "21.82", "253,420", "110,093", "0.972"},
    {"(b)", "15,027.49", "264.77", "56.76", "66,654", "38,357", "0.990"},
    {"(c)", "15,207.18", "248.24", "61.26", "42,366", "32,450", "0.991"},
    {"(d)", "14,969.37", "269.55", "55.53", "193,242", "39,279", "0.990"},
    {"(e)", "14,024.22", "513.66", "27.30", "203,994", "115,685", "0.970"},
    {"(f)", "11,825.03", "1,041.63", "11.35", "916,434", "635,014", "0.871"},
    {"Avg.", "14,423.26", "507.91", "39.01", "279,352", "161,813", "0.964"},
};

}  // namespace fcv::report
