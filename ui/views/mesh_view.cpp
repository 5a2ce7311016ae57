#include "views/mesh_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <cmath>

#include "recto/quality/heat_map.h"

namespace recto::ui {
namespace {

constexpr int kFloatsPerCorner = 11;  // position 3, normal 3, colour 3, uv 2

const char* kVertexShader = R"(#version 330
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
layout(location = 3) in vec2 uv;
uniform mat4 modelView;
uniform mat4 projection;
out vec3 viewNormal;
out vec3 fieldColour;
out vec2 textureCoordinate;
void main() {
  viewNormal = mat3(modelView) * normal;
  fieldColour = colour;
  textureCoordinate = uv;
  gl_Position = projection * modelView * vec4(position, 1.0);
})";

// Light comes from the viewer, so a surface facing the screen shows its colour unchanged;
// back faces (the verso side of a curled sheet) are lit alike.
const char* kFragmentShader = R"(#version 330
in vec3 viewNormal;
in vec3 fieldColour;
in vec2 textureCoordinate;
uniform int mode;  // 0 shaded, 1 textured, 2 field, 3 flat colour (camera lines)
uniform sampler2D image;
uniform vec3 flatColour;
out vec4 fragment;
void main() {
  if (mode == 3) { fragment = vec4(flatColour, 1.0); return; }
  float light = abs(normalize(viewNormal).z);
  vec3 base = mode == 1 ? texture(image, textureCoordinate).rgb
            : mode == 2 ? fieldColour
                        : vec3(0.85, 0.80, 0.70);
  float shade = mode == 0 ? 0.25 + 0.75 * light : 0.6 + 0.4 * light;
  fragment = vec4(base * shade, 1.0);
})";

}  // namespace

MeshView::MeshView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 200);
}

MeshView::~MeshView() {
  makeCurrent();
  glTexture_.reset();
  vbo_.destroy();
  cameraVbo_.destroy();
  vao_.destroy();
  cameraVao_.destroy();
  program_.reset();
  doneCurrent();
}

void MeshView::setMesh(const mesh::TriangleMesh& mesh, const QImage& texture) {
  const Eigen::MatrixX3d N = mesh.N.rows() == mesh.V.rows() ? mesh.N : mesh::vertexNormals(mesh.V, mesh.F);
  const bool textured = mesh.hasTexture() && !texture.isNull();
  corners_.assign(std::size_t(mesh.F.rows()) * 3 * kFloatsPerCorner, 0.0f);
  cornerVertex_.resize(std::size_t(mesh.F.rows()) * 3);
  vertexCount_ = mesh.V.rows();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      float* c = &corners_[(std::size_t(f) * 3 + std::size_t(k)) * kFloatsPerCorner];
      const Eigen::Index v = mesh.F(f, k);
      cornerVertex_[std::size_t(f) * 3 + std::size_t(k)] = int(v);
      for (int i = 0; i < 3; ++i) {
        c[i] = float(mesh.V(v, i));
        c[3 + i] = float(N(v, i));
        c[6 + i] = 0.6f;
      }
      if (textured) {
        c[9] = float(mesh.TC(mesh.FTC(f, k), 0));
        c[10] = float(1.0 - mesh.TC(mesh.FTC(f, k), 1));  // OBJ's v runs up, images run down
      }
    }
  }
  texture_ = textured ? texture.convertToFormat(QImage::Format_RGBA8888) : QImage();
  const Eigen::RowVector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  const Eigen::RowVector3d mid = 0.5 * (lo + hi);
  centre_ = QVector3D(float(mid(0)), float(mid(1)), float(mid(2)));
  radius_ = std::max(1e-6f, float(0.5 * (hi - lo).norm()));
  // Look at the side most normals face.
  const Eigen::RowVector3d facing = N.colwise().sum();
  QVector3D front(float(facing(0)), float(facing(1)), float(facing(2)));
  if (front.length() < 1e-9f) front = QVector3D(0, 0, 1);
  front.normalize();
  rotation_.setToIdentity();
  const QVector3D axis = QVector3D::crossProduct(front, QVector3D(0, 0, 1));
  const float angle = std::acos(std::clamp(QVector3D::dotProduct(front, QVector3D(0, 0, 1)), -1.0f, 1.0f));
  if (axis.length() > 1e-6f) rotation_.rotate(qRadiansToDegrees(angle), axis.normalized());
  else if (front.z() < 0) rotation_.rotate(180.0f, 1, 0, 0);
  mode_ = textured ? Mode::Textured : Mode::Shaded;
  resetView();
  dirty_ = true;
  update();
}

void MeshView::setField(const Eigen::VectorXd& values, double minimum, double maximum) {
  RECTO_CHECK(values.rows() == vertexCount_, "one field value per mesh vertex");
  RECTO_CHECK(maximum > minimum, "field scale needs maximum > minimum");
  for (std::size_t corner = 0; corner < cornerVertex_.size(); ++corner) {
    const double value = values(cornerVertex_[corner]);
    const auto rgb = std::isfinite(value) ? quality::colourMap((value - minimum) / (maximum - minimum))
                                          : std::array<std::uint8_t, 3>{150, 150, 150};
    float* c = &corners_[corner * kFloatsPerCorner];
    for (int i = 0; i < 3; ++i) c[6 + i] = float(rgb[std::size_t(i)]) / 255.0f;
  }
  dirty_ = true;
  setMode(Mode::Field);
}

void MeshView::setCameras(const std::vector<std::pair<QVector3D, QVector3D>>& centresAndDirections) {
  cameraLines_.clear();
  for (const auto& [centre, direction] : centresAndDirections) {
    const QVector3D end = centre + direction.normalized() * (0.15f * radius_);
    for (const QVector3D& p : {centre, end}) {
      cameraLines_.insert(cameraLines_.end(), {p.x(), p.y(), p.z(), 0, 0, 1, 0, 0, 0, 0, 0});
    }
  }
  dirty_ = true;
  update();
}

int MeshView::cameraCount() const { return int(cameraLines_.size() / (2 * kFloatsPerCorner)); }

void MeshView::setMode(Mode mode) {
  if (mode == Mode::Textured && texture_.isNull()) return;
  mode_ = mode;
  emit modeChanged(mode);
  update();
}

void MeshView::resetView() {
  pan_ = QVector3D();
  distance_ = 2.6f * radius_;
  update();
}

void MeshView::orbit(float yawDegrees, float pitchDegrees) {
  QMatrix4x4 turn;
  turn.rotate(yawDegrees, 0, 1, 0);
  turn.rotate(pitchDegrees, 1, 0, 0);
  rotation_ = turn * rotation_;
  update();
}

QMatrix4x4 MeshView::viewMatrix() const {
  QMatrix4x4 view;
  view.translate(pan_.x(), pan_.y(), -distance_);
  view *= rotation_;
  view.translate(-centre_);
  return view;
}

QMatrix4x4 MeshView::projectionMatrix() const {
  QMatrix4x4 projection;
  const float aspect = float(std::max(1, width())) / float(std::max(1, height()));
  projection.perspective(35.0f, aspect, std::max(1e-4f, distance_ - 2 * radius_), distance_ + 4 * radius_);
  return projection;
}

void MeshView::initializeGL() {
  initializeOpenGLFunctions();
  program_ = std::make_unique<QOpenGLShaderProgram>();
  program_->addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader);
  program_->addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader);
  program_->link();
  vao_.create();
  cameraVao_.create();
  vbo_.create();
  cameraVbo_.create();
  glEnable(GL_DEPTH_TEST);
  dirty_ = true;
}

void MeshView::upload() {
  auto fill = [&](QOpenGLVertexArrayObject& vao, QOpenGLBuffer& vbo, const std::vector<float>& values) {
    vao.bind();
    vbo.bind();
    vbo.allocate(values.data(), int(values.size() * sizeof(float)));
    const int stride = kFloatsPerCorner * sizeof(float);
    for (int location = 0, offset = 0; location < 4; ++location) {
      const int size = location == 3 ? 2 : 3;
      glEnableVertexAttribArray(GLuint(location));
      glVertexAttribPointer(GLuint(location), size, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<void*>(std::intptr_t(offset * sizeof(float))));
      offset += size;
    }
    vao.release();
  };
  fill(vao_, vbo_, corners_);
  fill(cameraVao_, cameraVbo_, cameraLines_);
  cornerCount_ = int(corners_.size() / kFloatsPerCorner);
  cameraVertexCount_ = int(cameraLines_.size() / kFloatsPerCorner);
  glTexture_.reset();
  if (!texture_.isNull()) {
    glTexture_ = std::make_unique<QOpenGLTexture>(texture_);
    glTexture_->setMinificationFilter(QOpenGLTexture::LinearMipMapLinear);
    glTexture_->setMagnificationFilter(QOpenGLTexture::Linear);
    glTexture_->setWrapMode(QOpenGLTexture::ClampToEdge);
  }
  dirty_ = false;
}

void MeshView::resizeGL(int, int) {}

void MeshView::paintGL() {
  if (dirty_) upload();
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (cornerCount_ == 0 || !program_->isLinked()) return;
  program_->bind();
  program_->setUniformValue("modelView", viewMatrix());
  program_->setUniformValue("projection", projectionMatrix());
  program_->setUniformValue("image", 0);
  program_->setUniformValue("mode", mode_ == Mode::Shaded ? 0 : mode_ == Mode::Textured ? 1 : 2);
  if (glTexture_ && mode_ == Mode::Textured) glTexture_->bind(0);
  vao_.bind();
  glDrawArrays(GL_TRIANGLES, 0, cornerCount_);
  vao_.release();
  if (cameraVertexCount_ > 0) {
    program_->setUniformValue("mode", 3);
    program_->setUniformValue("flatColour", QVector3D(1.0f, 0.75f, 0.2f));
    cameraVao_.bind();
    glDrawArrays(GL_LINES, 0, cameraVertexCount_);
    cameraVao_.release();
  }
  program_->release();
}

void MeshView::mousePressEvent(QMouseEvent* event) { lastMouse_ = event->position().toPoint(); }

void MeshView::mouseMoveEvent(QMouseEvent* event) {
  const QPoint delta = event->position().toPoint() - lastMouse_;
  lastMouse_ = event->position().toPoint();
  if (event->buttons() & Qt::LeftButton) {
    orbit(0.4f * float(delta.x()), 0.4f * float(delta.y()));
  } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    const float perPixel = 2.0f * distance_ * std::tan(qDegreesToRadians(17.5f)) / float(std::max(1, height()));
    pan_ += QVector3D(float(delta.x()) * perPixel, -float(delta.y()) * perPixel, 0);
    update();
  }
}

void MeshView::wheelEvent(QWheelEvent* event) {
  distance_ = std::clamp(distance_ * std::pow(0.999f, float(event->angleDelta().y())), 0.05f * radius_, 50.0f * radius_);
  update();
}

void MeshView::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_R: resetView(); break;
    case Qt::Key_1: setMode(Mode::Shaded); break;
    case Qt::Key_2: setMode(Mode::Textured); break;
    case Qt::Key_3: setMode(Mode::Field); break;
    default: QOpenGLWidget::keyPressEvent(event);
  }
}

void MeshView::mouseDoubleClickEvent(QMouseEvent*) { resetView(); }

}  // namespace recto::ui
