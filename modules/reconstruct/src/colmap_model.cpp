#include "recto/reconstruct/colmap_model.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "recto/core/durable_file.h"

namespace recto::reconstruct {
namespace fs = std::filesystem;
namespace {

Error malformed(const fs::path& file, const std::string& why) {
  return Error{ErrorCode::BadInput, file.string() + ": malformed COLMAP model (" + why + ")"};
}

// Little-endian binary reader with a sticky failure flag.
class BinaryReader {
 public:
  explicit BinaryReader(const fs::path& file) : in_(file, std::ios::binary) {}
  [[nodiscard]] bool ok() const { return bool(in_); }
  template <typename T>
  T read() {
    T value{};
    in_.read(reinterpret_cast<char*>(&value), sizeof(T));
    return value;
  }
  std::string readString() {
    std::string s;
    for (char c; in_.get(c) && c != '\0';) s.push_back(c);
    return s;
  }
  void skip(std::size_t bytes) { in_.seekg(std::streamoff(bytes), std::ios::cur); }

 private:
  std::ifstream in_;
};

Result<std::map<int, Intrinsics>> readCamerasBinary(const fs::path& file) {
  BinaryReader in(file);
  std::map<int, Intrinsics> cameras;
  const auto count = in.read<std::uint64_t>();
  if (!in.ok() || count > 1000000) return malformed(file, "bad camera count");
  for (std::uint64_t i = 0; i < count; ++i) {
    Intrinsics c;
    c.id = in.read<std::int32_t>();
    auto model = cameraModelFromId(in.read<std::int32_t>());
    if (!model) return malformed(file, model.error().message);
    c.model = *model;
    c.width = int(in.read<std::uint64_t>());
    c.height = int(in.read<std::uint64_t>());
    c.params.resize(std::size_t(cameraModelParameterCount(c.model)));
    for (double& p : c.params) p = in.read<double>();
    if (!in.ok()) return malformed(file, "truncated at camera " + std::to_string(i));
    cameras[c.id] = c;
  }
  return cameras;
}

Result<std::map<int, Intrinsics>> readCamerasText(const fs::path& file) {
  std::ifstream in(file);
  std::map<int, Intrinsics> cameras;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    Intrinsics c;
    std::string modelName;
    if (!(words >> c.id >> modelName >> c.width >> c.height)) return malformed(file, "bad line: " + line);
    auto model = cameraModelFromName(modelName);
    if (!model) return malformed(file, model.error().message);
    c.model = *model;
    c.params.resize(std::size_t(cameraModelParameterCount(c.model)));
    for (double& p : c.params) {
      if (!(words >> p)) return malformed(file, "too few parameters: " + line);
    }
    cameras[c.id] = c;
  }
  return cameras;
}

struct ImagePose {
  int imageId = 0, cameraId = 0;
  std::string name;
  Eigen::Quaterniond q;
  Eigen::Vector3d t;
  std::vector<Observation> observations;
};

Result<std::vector<ImagePose>> readImagesBinary(const fs::path& file) {
  BinaryReader in(file);
  std::vector<ImagePose> images;
  const auto count = in.read<std::uint64_t>();
  if (!in.ok() || count > 10000000) return malformed(file, "bad image count");
  for (std::uint64_t i = 0; i < count; ++i) {
    ImagePose p;
    p.imageId = in.read<std::int32_t>();
    const double qw = in.read<double>(), qx = in.read<double>(), qy = in.read<double>(), qz = in.read<double>();
    p.q = Eigen::Quaterniond(qw, qx, qy, qz).normalized();
    for (int k = 0; k < 3; ++k) p.t(k) = in.read<double>();
    p.cameraId = in.read<std::int32_t>();
    p.name = in.readString();
    const auto points = in.read<std::uint64_t>();
    if (!in.ok() || points > 100000000) return malformed(file, "truncated at image " + std::to_string(i));
    p.observations.resize(std::size_t(points));
    for (Observation& o : p.observations) {
      o.pixel.x() = in.read<double>();
      o.pixel.y() = in.read<double>();
      o.pointId = in.read<std::int64_t>();  // COLMAP's "none", the largest uint64, reads as −1
    }
    if (!in.ok()) return malformed(file, "truncated at image " + std::to_string(i));
    images.push_back(std::move(p));
  }
  return images;
}

Result<std::vector<ImagePose>> readImagesText(const fs::path& file) {
  std::ifstream in(file);
  std::vector<ImagePose> images;
  std::string line;
  bool poseLine = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    if (!poseLine) {  // the 2D observations line that follows each pose: X Y POINT3D_ID …
      std::istringstream words(line);
      for (Observation o; words >> o.pixel.x() >> o.pixel.y() >> o.pointId;) images.back().observations.push_back(o);
      poseLine = true;
      continue;
    }
    if (line.empty()) continue;
    std::istringstream words(line);
    ImagePose p;
    double qw, qx, qy, qz;
    if (!(words >> p.imageId >> qw >> qx >> qy >> qz >> p.t.x() >> p.t.y() >> p.t.z() >> p.cameraId >> p.name)) {
      return malformed(file, "bad image line: " + line);
    }
    p.q = Eigen::Quaterniond(qw, qx, qy, qz).normalized();
    images.push_back(std::move(p));
    poseLine = false;
  }
  return images;
}

Result<std::vector<SparsePoint>> readPointsBinary(const fs::path& file) {
  BinaryReader in(file);
  std::vector<SparsePoint> points;
  const auto count = in.read<std::uint64_t>();
  if (!in.ok() || count > 1000000000) return malformed(file, "bad point count");
  points.reserve(std::size_t(count));
  for (std::uint64_t i = 0; i < count; ++i) {
    SparsePoint p;
    p.id = std::int64_t(in.read<std::uint64_t>());
    for (int k = 0; k < 3; ++k) p.position(k) = in.read<double>();
    for (int k = 0; k < 3; ++k) p.colour(k) = in.read<std::uint8_t>();
    p.error = in.read<double>();
    const auto track = in.read<std::uint64_t>();
    if (!in.ok() || track > 1000000) return malformed(file, "truncated at point " + std::to_string(i));
    p.trackImageIds.reserve(std::size_t(track));
    for (std::uint64_t k = 0; k < track; ++k) {
      p.trackImageIds.push_back(int(in.read<std::uint32_t>()));
      (void)in.read<std::uint32_t>();  // the index of the 2D point in that image; read, so a cut file shows
    }
    points.push_back(p);
  }
  if (!in.ok()) return malformed(file, "truncated");
  return points;
}

Result<std::vector<SparsePoint>> readPointsText(const fs::path& file) {
  std::ifstream in(file);
  std::vector<SparsePoint> points;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    SparsePoint p;
    int r, g, b;
    if (!(words >> p.id >> p.position.x() >> p.position.y() >> p.position.z() >> r >> g >> b >> p.error)) {
      return malformed(file, "bad point line: " + line);
    }
    p.colour << std::uint8_t(r), std::uint8_t(g), std::uint8_t(b);
    for (long imageId, pointIndex; words >> imageId >> pointIndex;) p.trackImageIds.push_back(int(imageId));
    points.push_back(p);
  }
  return points;
}

}  // namespace

double SparseModel::meanReprojectionError() const {
  if (points.empty()) return 0.0;
  double sum = 0;
  for (const auto& p : points) sum += p.error;
  return sum / double(points.size());
}

Result<SparseModel> readColmapModel(const fs::path& folder) {
  const bool binary = fs::exists(folder / "cameras.bin") && fs::exists(folder / "images.bin");
  const bool text = fs::exists(folder / "cameras.txt") && fs::exists(folder / "images.txt");
  if (!binary && !text) return Error{ErrorCode::NotFound, "no COLMAP model (cameras and images) in " + folder.string()};
  auto intrinsics = binary ? readCamerasBinary(folder / "cameras.bin") : readCamerasText(folder / "cameras.txt");
  if (!intrinsics) return intrinsics.error();
  auto poses = binary ? readImagesBinary(folder / "images.bin") : readImagesText(folder / "images.txt");
  if (!poses) return poses.error();
  SparseModel model;
  std::vector<ImagePose> images = std::move(poses).value();
  for (ImagePose& p : images) {
    auto it = intrinsics->find(p.cameraId);
    if (it == intrinsics->end()) {
      return malformed(folder / (binary ? "images.bin" : "images.txt"),
                       "image " + p.name + " refers to missing camera " + std::to_string(p.cameraId));
    }
    Camera c;
    c.imageId = p.imageId;
    c.imageName = p.name;
    c.intrinsics = it->second;
    c.rotation = p.q;
    c.translation = p.t;
    c.observations = std::move(p.observations);
    model.cameras.push_back(std::move(c));
  }
  std::sort(model.cameras.begin(), model.cameras.end(),
            [](const Camera& a, const Camera& b) { return a.imageName < b.imageName; });
  const fs::path pointsFile = folder / (binary ? "points3D.bin" : "points3D.txt");
  if (fs::exists(pointsFile)) {
    auto points = binary ? readPointsBinary(pointsFile) : readPointsText(pointsFile);
    if (!points) return points.error();
    model.points = std::move(points).value();
  }
  return model;
}

std::string colmapCamerasText(const SparseModel& model) {
  std::map<int, Intrinsics> intrinsics;
  for (const Camera& c : model.cameras) intrinsics[c.intrinsics.id] = c.intrinsics;
  std::ostringstream cameras;
  cameras.precision(17);
  cameras << "# Camera list: CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n# Number of cameras: " << intrinsics.size() << "\n";
  for (const auto& [id, c] : intrinsics) {
    cameras << id << ' ' << cameraModelName(c.model) << ' ' << c.width << ' ' << c.height;
    for (double p : c.params) cameras << ' ' << p;
    cameras << '\n';
  }
  return cameras.str();
}

Status writeColmapModelText(const fs::path& folder, const SparseModel& model) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  std::ostringstream images, points;
  images.precision(17);
  points.precision(17);
  // Each point's track from the images' observations, so the two files agree.
  std::map<std::int64_t, std::vector<std::pair<int, std::size_t>>> tracks;
  for (const Camera& c : model.cameras) {
    for (std::size_t k = 0; k < c.observations.size(); ++k) {
      if (c.observations[k].pointId >= 0) tracks[c.observations[k].pointId].emplace_back(c.imageId, k);
    }
  }
  images << "# Image list: IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME, then POINTS2D[] as (X, Y, POINT3D_ID)\n"
         << "# Number of images: " << model.cameras.size() << "\n";
  for (const Camera& c : model.cameras) {
    const Eigen::Quaterniond& q = c.rotation;
    images << c.imageId << ' ' << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << c.translation.x() << ' '
           << c.translation.y() << ' ' << c.translation.z() << ' ' << c.intrinsics.id << ' ' << c.imageName << '\n';
    for (std::size_t k = 0; k < c.observations.size(); ++k) {
      const Observation& o = c.observations[k];
      images << (k > 0 ? " " : "") << o.pixel.x() << ' ' << o.pixel.y() << ' ' << o.pointId;
    }
    images << '\n';
  }
  points << "# 3D point list: POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
         << "# Number of points: " << model.points.size() << "\n";
  for (const SparsePoint& p : model.points) {
    points << p.id << ' ' << p.position.x() << ' ' << p.position.y() << ' ' << p.position.z() << ' ' << int(p.colour(0))
           << ' ' << int(p.colour(1)) << ' ' << int(p.colour(2)) << ' ' << p.error;
    if (auto it = tracks.find(p.id); it != tracks.end()) {
      for (const auto& [imageId, index] : it->second) points << ' ' << imageId << ' ' << index;
    }
    points << '\n';
  }
  if (auto s = writeFileDurably(folder / "cameras.txt", colmapCamerasText(model)); !s) return s;
  if (auto s = writeFileDurably(folder / "images.txt", images.str()); !s) return s;
  return writeFileDurably(folder / "points3D.txt", points.str());
}

}  // namespace recto::reconstruct
