#include "aeroelastic/wing_strips.hpp"

#include "core/error.hpp"

namespace ase {

StripModel wing_strip_model(const structure::ModalModel& mm, double span,
                            const WingStripOptions& o) {
  if (o.strips < 1 || !(span > 0.0))
    throw InputError("wing strips: need strips >= 1 and span > 0 (found " +
                     std::to_string(o.strips) + " strips)");
  StripModel m;
  m.reference_semichord = o.semichord;
  m.gust_reference_x = o.gust_reference_x;
  const double dy = span / o.strips;
  const bool flap = o.hinge < 1.0 && o.flap_end > o.flap_start;
  const int n = mm.num_modes();
  m.modes.resize(n);
  for (int j = 0; j < n; ++j)
    m.modes[j].name = j < static_cast<int>(mm.model.dofs.size()) ? mm.model.dofs[j].name
                                                                 : "mode" + std::to_string(j + 1);
  StripShape flap_shape;
  flap_shape.name = o.flap_name;
  for (int s = 0; s < o.strips; ++s) {
    StripStation st;
    st.y = (s + 0.5) * dy;
    st.weight = dy;
    st.section.semichord = o.semichord;
    st.section.axis = o.axis;
    st.section.hinge = flap ? o.hinge : 1.0;
    m.stations.push_back(st);
    const Matrix sh = mm.shapes_at(st.y);  // rows u v w phi w' v'
    for (int j = 0; j < n; ++j) {
      m.modes[j].w.push_back(sh(2, j));
      m.modes[j].theta.push_back(-sh(3, j));
      m.modes[j].beta.push_back(0.0);
    }
    const bool in_flap = flap && st.y >= o.flap_start && st.y <= o.flap_end;
    flap_shape.w.push_back(0.0);
    flap_shape.theta.push_back(0.0);
    flap_shape.beta.push_back(in_flap ? 1.0 : 0.0);
  }
  if (flap) m.controls.push_back(flap_shape);
  if (o.gust) m.gusts.push_back("gust");
  return m;
}

}  // namespace ase
