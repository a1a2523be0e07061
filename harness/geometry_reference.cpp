// harness/geometry_reference.cpp — see geometry_reference.hpp.
#include "harness/geometry_reference.hpp"

#include <stdexcept>

namespace fcv {

GeometryReference open_geometry_reference(const ContactSet& cs, const ContactSet& g) {
  if (g.dim != cs.dim || g.size() != cs.size() || g.mu != cs.mu)
    throw std::invalid_argument("the exact geometry " + g.file + " must have the dim, mu and count of " + cs.file +
                                " (contact i of one is contact i of the other)");
  GeometryReference gr;
  gr.present = true;
  gr.file = g.file;
  gr.object = g.object;
  return gr;
}

}  // namespace fcv
