// Interop with the quadruped imitation frameworks: AMP_for_hardware's JSON motion files (61
// values a frame) and motion_imitation's (19 values a frame), read and written.
#pragma once

#include <Eigen/Core>
#include <string>

#include "formats/artifact.h"
#include "motion/robot_motion.h"
#include "robot/robot_config.h"

namespace csi::motion {

// The common container: {"LoopMode", "FrameDuration", ..., "Frames": [[...], ...]}.
struct FramesJson {
  double frame_duration_s = 0.0;
  std::string loop_mode = "Wrap";
  Eigen::MatrixXd frames;  // one row per frame
};

// Throws InputError / FormatError (not JSON, no Frames, ragged rows, non-numbers).
FramesJson ReadFramesJson(const std::string& path);

// Frame layouts, both in the robot yaml's joint order:
//  motion_imitation: root pos 3, root quat x y z w 4, joint pos nq.
//  AMP_for_hardware: those, then foot positions in the root frame 3 nf, root linear and angular
//  velocity in the root frame 3 + 3, joint velocities nq, foot velocities in the root frame 3 nf.
enum class FramesLayout { kMotionImitation, kAmpForHardware };

// A motion from either layout (the first 7 + nq values of each frame), in the robot yaml's
// joint order, at the file's rate. FormatError when frames are too short for the robot.
RobotMotion MotionFromFramesJson(const robot::Robot& robot, const FramesJson& frames, const std::string& path);

// Writes a motion artifact in one of the layouts (atomically).
void WriteFramesJson(const std::string& path, const robot::Robot& robot, const formats::Artifact& motion,
                     FramesLayout layout);

}  // namespace csi::motion
