// recto-cli flatten: the flatteners of modules/param for batch use and comparison.
#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

#include "command.h"
#include "recto/mesh/mesh_io.h"
#include "recto/param/arap.h"
#include "recto/param/distortion.h"
#include "recto/param/lscm.h"

namespace recto::cli {
namespace {

int flatten(const Args& args) {
  auto meshPath = args.required("mesh");
  if (!meshPath) return fail(meshPath.error());
  auto outPath = args.required("out");
  if (!outPath) return fail(outPath.error());
  const std::string method = args.value("method").value_or("lscm");
  if (method != "lscm" && method != "arap" && method != "injective") {
    return fail({ErrorCode::BadInput, "--method must be lscm, arap or injective, not \"" + method + "\""});
  }
  auto mesh = mesh::readMesh(*meshPath);
  if (!mesh) return fail(mesh.error());
  TerminalProgress progress(!args.flag("json") && stderrIsTerminal());
  const auto start = std::chrono::steady_clock::now();
  Eigen::MatrixX2d uv;
  int iterations = 1;
  if (method == "lscm") {
    auto r = param::lscm(mesh->V, mesh->F, {}, progress.context());
    if (!r) return fail(r.error());
    uv = r->uv;
  } else {
    auto r = method == "arap" ? param::arap(mesh->V, mesh->F, {}, progress.context())
                              : param::injectiveArap(mesh->V, mesh->F, {}, progress.context());
    if (!r) return fail(r.error());
    uv = r->uv;
    iterations = r->report.iterations;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto metrics = param::distortion(mesh->V, mesh->F, uv);
  if (!metrics) return fail(metrics.error());
  mesh::TriangleMesh flat;
  flat.V.resize(mesh->V.rows(), 3);
  flat.V << uv, Eigen::VectorXd::Zero(uv.rows());
  flat.F = mesh->F;
  if (auto s = mesh::writeMesh(*outPath, flat); !s) return fail(s.error());
  if (args.flag("json")) {
    printJson(nlohmann::json{{"method", method},
                             {"seconds", seconds},
                             {"vertices", flat.V.rows()},
                             {"faces", flat.F.rows()},
                             {"flipped", metrics->flipped},
                             {"iterations", iterations},
                             {"l2_stretch", metrics->l2Stretch},
                             {"linf_stretch", metrics->lInfStretch},
                             {"area_ratio", metrics->surfaceArea > 0 ? metrics->flatArea / metrics->surfaceArea : 0.0},
                             {"out", *outPath}}.dump(2));
  } else {
    std::cout << "flattened " << flat.F.rows() << " triangles by " << method << " in " << seconds << " s, "
              << metrics->flipped << " flipped, L2 stretch " << metrics->l2Stretch << " -> " << *outPath << "\n";
  }
  return kExitOk;
}

}  // namespace

std::vector<Command> paramCommands() {
  return {
      {"flatten", "--mesh IN.obj|IN.ply --method lscm|arap|injective --out OUT.obj",
       "Flatten a disc-shaped mesh; writes (u, v, 0) per vertex with the same vertices and faces.",
       {{"mesh", true, "IN: the mesh to flatten (.obj, .ply or .off; a topological disc)"},
        {"method", true, "METHOD: lscm (default), arap (local/global from LSCM) or injective (ARAP, never folding)"},
        {"out", true, "OUT: the flat mesh to write (.obj or .ply)"}},
       flatten},
  };
}

}  // namespace recto::cli
