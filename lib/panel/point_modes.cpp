#include "asekit/panel/point_modes.hpp"

#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/panel/spline.hpp"

namespace ase {

DlmModel point_mode_dlm_model(BoxLayout layout, Symmetry symmetry, double reference_chord,
                              double gust_reference_x, const PointModes& modes,
                              const std::vector<std::vector<int>>& panel_points, bool gust) {
  if (!(reference_chord > 0.0))
    throw InputError("reference chord " + format_double(reference_chord) + ", expected > 0");
  const auto np = modes.points.rows();
  const auto nm = static_cast<Eigen::Index>(modes.names.size());
  if (nm == 0) throw InputError("no mode shapes");
  if (modes.translations.size() != modes.names.size())
    throw InputError(std::to_string(modes.names.size()) + " mode names and " +
                     std::to_string(modes.translations.size()) + " shapes, expected one each");
  for (std::size_t k = 0; k < modes.translations.size(); ++k)
    if (modes.translations[k].rows() != np)
      throw InputError("mode '" + modes.names[k] +
                       "': " + std::to_string(modes.translations[k].rows()) +
                       " translations, expected " + std::to_string(np) + " (one per point)");
  DlmModel d;
  d.layout = std::move(layout);
  d.symmetry = symmetry;
  d.reference_chord = reference_chord;
  d.gust_reference_x = gust_reference_x;
  d.mode_names = modes.names;
  if (gust) d.gust_names = {"gust"};
  const int nb = d.layout.num_boxes();
  d.displacement = Eigen::MatrixXd::Zero(nb, nm);
  d.slope = d.displacement;
  for (std::size_t p = 0; p < d.layout.panels.size(); ++p) {
    const LiftingPanel& panel = d.layout.panels[p];
    std::vector<int> use;
    if (p < panel_points.size()) use = panel_points[p];
    if (use.empty())
      for (Eigen::Index i = 0; i < np; ++i) use.push_back(static_cast<int>(i));
    std::vector<int> boxes;
    for (int b = 0; b < nb; ++b)
      if (d.layout.boxes[static_cast<std::size_t>(b)].panel == static_cast<int>(p))
        boxes.push_back(b);
    const AeroBox& first = d.layout.boxes[static_cast<std::size_t>(boxes.front())];
    // The panel's plane: x streamwise, s along the span in the plane (as SPLINE1).
    const Vector3 n = first.normal, sdir(0.0, std::cos(first.dihedral), std::sin(first.dihedral));
    const Vector3& p1 = panel.root_leading_edge;
    const auto ng = static_cast<Eigen::Index>(use.size());
    Eigen::MatrixX2d gxy(ng, 2), bxy(static_cast<Eigen::Index>(boxes.size()), 2);
    Eigen::MatrixXd w(ng, nm);
    for (Eigen::Index i = 0; i < ng; ++i) {
      const int row = use[static_cast<std::size_t>(i)];
      if (row < 0 || row >= np)
        throw InputError(panel.name + ": point " + std::to_string(row + 1) + ", expected 1 to " +
                         std::to_string(np));
      const Vector3 q = modes.points.row(row).transpose() - p1;
      gxy.row(i) << q.x(), q.dot(sdir);
      for (Eigen::Index k = 0; k < nm; ++k)
        w(i, k) = modes.translations[static_cast<std::size_t>(k)].row(row).dot(n);
    }
    for (std::size_t j = 0; j < boxes.size(); ++j) {
      const Vector3 q = d.layout.boxes[static_cast<std::size_t>(boxes[j])].centroid - p1;
      bxy.row(static_cast<Eigen::Index>(j)) << q.x(), q.dot(sdir);
    }
    const SurfaceSpline sp(gxy, panel.name);
    const Eigen::MatrixXd h = sp.values(bxy) * w, sl = sp.x_slopes(bxy) * w;
    for (std::size_t j = 0; j < boxes.size(); ++j) {
      d.displacement.row(boxes[j]) = h.row(static_cast<Eigen::Index>(j));
      d.slope.row(boxes[j]) = sl.row(static_cast<Eigen::Index>(j));
    }
  }
  return d;
}

void add_control_surfaces(DlmModel& model, const std::vector<ControlSurface>& controls) {
  for (const ControlSurface& c : controls) {
    if (c.box_ids.empty()) throw InputError("control surface '" + c.name + "': no boxes");
    if (!(c.hinge_axis.norm() > 0.0))
      throw InputError("control surface '" + c.name + "': a hinge axis of zero length");
    const Vector3 axis = c.hinge_axis.normalized();
    const Eigen::Index col = model.displacement.cols();
    model.displacement.conservativeResize(Eigen::NoChange, col + 1);
    model.slope.conservativeResize(Eigen::NoChange, col + 1);
    model.displacement.col(col).setZero();
    model.slope.col(col).setZero();
    for (int id : c.box_ids) {
      const int b = model.layout.box_index(id);
      if (b < 0)
        throw InputError("control surface '" + c.name + "': box " + std::to_string(id) +
                         " is not a box of any panel");
      const BoxMotion h =
          hinge_rotation(model.layout.boxes[static_cast<std::size_t>(b)], c.hinge_point, axis);
      model.displacement(b, col) = c.effectiveness * h.displacement;
      model.slope(b, col) = c.effectiveness * h.slope;
    }
    model.control_names.push_back(c.name);
  }
}

}  // namespace ase
