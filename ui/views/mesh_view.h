#pragma once
/// A 3D view of a mesh (QOpenGLWidget): shaded, textured, or coloured by a per-vertex field on
/// a fixed scale (the DPI heat map), with the cameras that took it. Left drag orbits, right or
/// middle drag pans, the wheel zooms, R resets, 1/2/3 switch shaded/texture/field.
#include <QImage>
#include <QMatrix4x4>
#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLTexture>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>
#include <QVector3D>

#include <memory>
#include <optional>
#include <vector>

#include "recto/mesh/triangle_mesh.h"

namespace recto::ui {

class MeshView : public QOpenGLWidget, protected QOpenGLExtraFunctions {
  Q_OBJECT
 public:
  enum class Mode { Shaded, Textured, Field };

  explicit MeshView(QWidget* parent = nullptr);
  ~MeshView() override;

  /// Shows `mesh`; `texture` is used in Textured mode when the mesh has texture coordinates.
  void setMesh(const mesh::TriangleMesh& mesh, const QImage& texture = {});
  /// Colours vertices by `values` (NaN = grey) mapped from [minimum, maximum] onto the colour
  /// map of the quality heat maps, and switches to Field mode.
  void setField(const Eigen::VectorXd& values, double minimum, double maximum);
  /// Camera centres and viewing directions to draw as short lines (model units).
  void setCameras(const std::vector<std::pair<QVector3D, QVector3D>>& centresAndDirections);
  /// How many cameras are drawn.
  [[nodiscard]] int cameraCount() const;
  void setMode(Mode mode);
  [[nodiscard]] Mode mode() const { return mode_; }
  /// Frames the whole mesh, seen from the side its normals face.
  void resetView();
  /// Turns the view by the given angles in degrees (what a left drag does).
  void orbit(float yawDegrees, float pitchDegrees);
  [[nodiscard]] bool hasTexture() const { return !texture_.isNull(); }

 signals:
  void modeChanged(recto::ui::MeshView::Mode mode);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

 private:
  void upload();
  [[nodiscard]] QMatrix4x4 viewMatrix() const;
  [[nodiscard]] QMatrix4x4 projectionMatrix() const;

  // One entry per triangle corner: position, normal, field colour, texture coordinate.
  std::vector<float> corners_;
  std::vector<int> cornerVertex_;  // the mesh vertex of each corner, for fields
  std::vector<float> cameraLines_;
  QImage texture_;
  bool dirty_ = false;
  Mode mode_ = Mode::Shaded;

  QVector3D centre_;
  float radius_ = 1.0f;
  QMatrix4x4 rotation_;
  QVector3D pan_;
  float distance_ = 3.0f;
  QPoint lastMouse_;

  std::unique_ptr<QOpenGLShaderProgram> program_;
  QOpenGLVertexArrayObject vao_, cameraVao_;
  QOpenGLBuffer vbo_{QOpenGLBuffer::VertexBuffer}, cameraVbo_{QOpenGLBuffer::VertexBuffer};
  std::unique_ptr<QOpenGLTexture> glTexture_;
  int cornerCount_ = 0, cameraVertexCount_ = 0;
  Eigen::Index vertexCount_ = 0;
};

}  // namespace recto::ui
