#include "domino_sim/ros_bridge/bag_recorder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace domino_sim {
namespace ros_bridge {

std::string BagRecorder::open(const std::string& path, bool overwrite) {
  close();
  error_.clear();
  messages_ = 0;
  if (path.empty()) return "bag: empty path; allowed a writable file path";
  // the directory must exist and be writable (rosbag's own message is less clear)
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  if (access(dir.c_str(), W_OK) != 0)
    return "bag: cannot write '" + path + "': directory '" + dir + "': " + std::strerror(errno) +
           "; allowed a writable file path";
  if (!overwrite) {
    // claim the path atomically: an existing file (a bag of an earlier run) is never truncated
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0 && errno == EEXIST)
      return "bag: '" + path + "' exists; not overwriting it (parameter ~bag = '" + path +
             "'; set ~record_overwrite to true to replace it, or choose another ~bag)";
    if (fd < 0)
      return "bag: cannot write '" + path + "': " + std::strerror(errno) + "; allowed a writable file path";
    ::close(fd);
  }
  try {
    auto bag = std::make_unique<rosbag::Bag>();
    bag->open(path, rosbag::bagmode::Write);
    bag_ = std::move(bag);
    path_ = path;
  } catch (const rosbag::BagException& ex) {
    return "bag: cannot write '" + path + "': " + ex.what() + "; allowed a writable file path";
  }
  return "";
}

void BagRecorder::close() {
  if (!bag_) return;
  try {
    bag_->close();
  } catch (const rosbag::BagException& ex) {
    error_ = "bag: closing '" + path_ + "' failed: " + ex.what();
  }
  bag_.reset();
}

}  // namespace ros_bridge
}  // namespace domino_sim
