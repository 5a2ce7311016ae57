#pragma once
/// Writers of a synthetic folio's ground truth. Every file goes through a temporary name and
/// a rename (writeFileDurably).
///  - cameras.txt / images.txt / points3D.txt: COLMAP's text model, one RADIAL camera per
///    image (zoom varies), poses world → camera in the sheet's metric frame (mm).
///  - page.png (RGBA, alpha 0 where parchment is missing) and page.json (layout truth).
///  - mesh.ply: the damaged sheet with flat_x, flat_y per vertex and the per-face Jacobian.
///  - dpi.ply: the same vertices with flat_x, flat_y, dpi, anisotropy, best_image.
///  - folio.obj + folio.mtl + folio.png: the sheet with its per-triangle texture atlas.
///  - scene.json: colour checker (patch centres, pitch), bearings, lights, image roles.
#include <filesystem>
#include <string>
#include <vector>

#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/synth/camera.h"
#include "recto/synth/damage.h"
#include "recto/synth/effective_dpi.h"
#include "recto/synth/page.h"
#include "recto/synth/scene.h"
#include "recto/synth/texture_atlas.h"

namespace recto::synth {

/// COLMAP cameras.txt, images.txt (with empty 2D point lists) and an empty points3D.txt.
Status writeColmapModel(const std::filesystem::path& folder, const std::vector<Camera>& cameras);

/// page.json: page size (mm), dpi, margins, line spacing, lines (kind, x-height, baseline
/// polyline in flat mm), glyphs (character, line, ink box in flat mm), preset and seed.
std::string pageJson(const Page& page, Preset preset, std::uint64_t seed);
Status writePagePng(const std::filesystem::path& path, const Page& page);

/// scene.json: checker, bearings, lights, the fold and each image's role and focus distance.
std::string sceneJson(const Scene& scene, const Fold& fold, const std::vector<Camera>& cameras);

/// mesh.ply (binary, double precision) of the truth sheet as makeSheetMesh made it.
Status writeTruthMesh(const std::filesystem::path& path, const mesh::TriangleMesh& sheet);

/// dpi.ply: vertices, faces, flat_x, flat_y, dpi, anisotropy and best_image (COLMAP image id,
/// 0 when unseen).
Status writeDpiMesh(const std::filesystem::path& path, const mesh::TriangleMesh& sheet,
                    const std::vector<Camera>& cameras, const VertexSampling& sampling);

/// folio.obj, folio.mtl and the atlas image folio.png in `folder`. Only positions, texture
/// coordinates and faces are written: nothing that reveals the flat page.
Status writeTexturedFolio(const std::filesystem::path& folder, const mesh::TriangleMesh& sheet, const TextureAtlas& atlas);

}  // namespace recto::synth
