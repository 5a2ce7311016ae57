#pragma once
/// An MDI document showing one mesh file in a MeshView, with a colouring chooser (shaded,
/// texture, and each per-vertex field the file carries, such as dpi and anisotropy from
/// `recto-cli quality`) and the legend of the field's fixed scale.
#include <QWidget>

#include <filesystem>

#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"

class QComboBox;
class QLabel;

namespace recto::ui {

class MeshView;

class MeshViewer : public QWidget {
  Q_OBJECT
 public:
  explicit MeshViewer(QWidget* parent = nullptr);
  /// Loads a .ply/.obj/.off file (and an OBJ's texture); the error says why not.
  Status load(const std::filesystem::path& path);
  [[nodiscard]] MeshView* view() const { return view_; }
  [[nodiscard]] QComboBox* colouring() const { return colouring_; }
  /// The fixed scale Recto uses for a field: DPI 0–900, anisotropy 1–4, others their range.
  static std::pair<double, double> fieldScale(const std::string& name, const Eigen::VectorXd& values);

 private:
  void applyColouring(int index);
  MeshView* view_;
  QComboBox* colouring_;
  QLabel* legend_;
  mesh::TriangleMesh mesh_;
};

}  // namespace recto::ui
