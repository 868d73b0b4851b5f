// coop-kin: prints the Panda's TCP pose, the points of interest and the object
// Jacobian for a joint vector given on the command line (default: ready pose).

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "coop/cli/cli.hpp"
#include "coop/kinematics.hpp"

namespace {

using Model = coop::PandaModel;
constexpr int kDof = Model::kDof;

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "coop-kin: %s (coop-kin --help lists the options)\n", message.c_str());
  std::exit(2);
}

double parseNumber(const std::string& text, const std::string& what) {
  if (text.empty()) fail(what + ": empty value");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE) {
    fail(what + ": '" + text + "' is not a number");
  }
  if (!std::isfinite(v)) fail(what + ": '" + text + "' is not finite");
  return v;
}

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return parts;
}

void printVector(const char* name, const coop::Vec3<double>& v) {
  std::printf("%-8s [% .6f, % .6f, % .6f]\n", name, v.x(), v.y(), v.z());
}

}  // namespace

int main(int argc, char** argv) {
  coop::Transform<double> ee_T_obj;
  ee_T_obj.p = coop::Vec3<double>(0.171109, 0.0, 0.0);
  coop::cli::App app("coop-kin",
                      "Prints the Panda's TCP pose, the points of interest and the object\n"
                      "Jacobian for a joint vector (default: the ready pose\n"
                      "[0,-pi/4,0,-3pi/4,0,pi/2,pi/4]).");
  std::vector<std::string> args;
  double grasp[3] = {0.171109, 0.0, 0.0};
  app.positional("Q", args, "joint positions [rad]: 7 arguments or one comma-separated list");
  app.numbers("--grasp", grasp, 3,
              "'X,Y,Z' object origin in the TCP frame [m] (default 0.171109,0,0: the middle\n"
              "of the paper's two-arm set-up)");
  if (const auto rc = app.parse(argc, argv)) return *rc;
  ee_T_obj.p = coop::Vec3<double>(grasp[0], grasp[1], grasp[2]);
  std::vector<std::string> joint_texts;
  for (const auto& arg : args)
    for (const auto& part : splitCommas(arg)) {
      // Each value is a number before they are counted: "-- -y" names "-y".
      (void)parseNumber(part, "joint " + std::to_string(joint_texts.size() + 1));
      joint_texts.push_back(part);
    }

  coop::JointVector<double, Model> q;
  if (joint_texts.empty()) {
    for (int i = 0; i < kDof; ++i) q(i) = Model::kQReady[static_cast<std::size_t>(i)];
  } else {
    if (joint_texts.size() != static_cast<std::size_t>(kDof)) {
      fail("expected " + std::to_string(kDof) + " joint values, got " +
           std::to_string(joint_texts.size()));
    }
    for (int i = 0; i < kDof; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const std::string what = "joint " + std::to_string(i + 1);
      q(i) = parseNumber(joint_texts[k], what);
      if (q(i) < Model::kQMin[k] || q(i) > Model::kQMax[k]) {
        char range[96];
        std::snprintf(range, sizeof range, " = %g rad is outside its limits [%g, %g]", q(i),
                      Model::kQMin[k], Model::kQMax[k]);
        fail(what + range);
      }
    }
  }

  coop::KinematicsData<double, Model> data;
  coop::forwardKinematics(data, q);
  const coop::Quat<double> quat = coop::quaternionFromRotation(data.tcp.R);

  std::printf("q [rad]  [");
  for (int i = 0; i < kDof; ++i) std::printf("%s% .6f", i ? ", " : "", q(i));
  std::printf("]\n\nTCP pose in the base frame\n");
  printVector("p [m]", data.tcp.p);
  std::printf("q wxyz   [% .6f, % .6f, % .6f, % .6f]\n", quat.w(), quat.x(), quat.y(), quat.z());
  std::printf("R\n");
  for (int r = 0; r < 3; ++r) {
    std::printf("         [% .6f, % .6f, % .6f]\n", data.tcp.R(r, 0), data.tcp.R(r, 1),
                data.tcp.R(r, 2));
  }
  std::printf("\nPoints of interest [m] (grasp offset %.6f, %.6f, %.6f in the TCP frame)\n",
              ee_T_obj.p.x(), ee_T_obj.p.y(), ee_T_obj.p.z());
  for (const coop::Poi poi : coop::kAllPois) {
    printVector(coop::toString(poi), coop::poiPosition(data, ee_T_obj, poi));
  }
  coop::Jacobian<double, Model> J;
  coop::objectJacobian(data, ee_T_obj, J);
  std::printf("\nObject Jacobian J_obj (6x7; rows vx vy vz wx wy wz, columns joints 1..7)\n");
  for (int r = 0; r < 6; ++r) {
    std::printf("  [");
    for (int c = 0; c < kDof; ++c) std::printf("%s% .6f", c ? ", " : "", J(r, c));
    std::printf("]\n");
  }
  return 0;
}
