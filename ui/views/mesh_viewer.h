#pragma once
/// An MDI document showing one mesh file in a MeshView, with a colouring chooser (shaded,
/// texture, and each per-vertex field the file carries, such as dpi and anisotropy from
/// `recto-cli quality`), the legend of the field's fixed scale, and — when the mesh belongs to
/// a reconstruction run (its sparse/ model next to the mesh's folder) — the cameras that took
/// it, shown or hidden with the Cameras box (C).
#include <QVector3D>
#include <QWidget>

#include <filesystem>
#include <utility>
#include <vector>

#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"

class QCheckBox;
class QComboBox;
class QLabel;

namespace recto::ui {

class MeshView;

class MeshViewer : public QWidget {
  Q_OBJECT
 public:
  explicit MeshViewer(QWidget* parent = nullptr);
  ~MeshViewer() override;
  /// Loads a .ply/.obj/.off file (and an OBJ's texture); the error says why not.
  Status load(const std::filesystem::path& path);
  [[nodiscard]] MeshView* view() const { return view_; }
  [[nodiscard]] QComboBox* colouring() const { return colouring_; }
  [[nodiscard]] QCheckBox* cameras() const { return cameras_; }
  /// The cameras found with the mesh, centre and viewing direction (none: the Cameras box is
  /// disabled).
  [[nodiscard]] const std::vector<std::pair<QVector3D, QVector3D>>& cameraPoses() const { return cameraPoses_; }
  /// The fixed scale Recto uses for a field: DPI 0–900, anisotropy 1–4, others their range.
  static std::pair<double, double> fieldScale(const std::string& name, const Eigen::VectorXd& values);

 private:
  void applyColouring(int index);
  void loadCameras(const std::filesystem::path& meshPath);
  MeshView* view_;
  QComboBox* colouring_;
  QLabel* legend_;
  QCheckBox* cameras_;
  mesh::TriangleMesh mesh_;
  std::vector<std::pair<QVector3D, QVector3D>> cameraPoses_;  // centre, viewing direction
};

}  // namespace recto::ui
