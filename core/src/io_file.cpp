// File helpers around the JSON readers and writers.

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "articulate/error.h"
#include "articulate/io.h"

namespace articulate {

namespace {

// Re-raises a parse error with the file named in the message, keeping the JSON path as field.
template <typename Parse>
auto parseFile(const std::string& path, Parse parse) {
  const std::string text = readTextFile(path);
  try {
    return parse(text);
  } catch (const Error& error) {
    const std::string what = error.what();
    const std::string problem = what.substr(std::min(what.size(), error.field().size() + 2));
    throw Error(error.field(), problem + " (in file '" + path + "')");
  }
}

}  // namespace

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error("path", "cannot open '" + path + "' for reading: " + std::generic_category().message(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error("path", "cannot read '" + path + "'");
  return text.str();
}

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw Error("path", "cannot open '" + path + "' for writing: " + std::generic_category().message(errno));
  out << text;
  out.flush();
  if (!out) throw Error("path", "cannot write '" + path + "'");
}

Skeleton loadSkeleton(const std::string& path) {
  return parseFile(path, [](const std::string& text) { return skeletonFromJson(text); });
}

void saveSkeleton(const std::string& path, const Skeleton& skeleton) {
  writeTextFile(path, skeletonToJson(skeleton));
}

Eigen::VectorXd loadPose(const std::string& path, const Skeleton& skeleton) {
  return parseFile(path, [&skeleton](const std::string& text) { return poseFromJson(text, skeleton); });
}

void savePose(const std::string& path, const Skeleton& skeleton, const Eigen::VectorXd& pose) {
  writeTextFile(path, poseToJson(skeleton, pose));
}

Clip loadClip(const std::string& path, const Skeleton& skeleton) {
  return parseFile(path, [&skeleton](const std::string& text) { return clipFromJson(text, skeleton); });
}

void saveClip(const std::string& path, const Clip& clip) { writeTextFile(path, clipToJson(clip)); }

}  // namespace articulate
