#include "view_recorder.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace shoal::agent_app {

ViewRecorder::ViewRecorder(const std::filesystem::path& file) : out_(file) {
  if (!out_) throw std::runtime_error("cannot write --record-views file " + file.string());
  // an obstacle row is one sensed boundary segment: other_id its piece, (x, y)-(x1, y1) its ends
  out_ << "step,time_s,robot_id,self_x,self_y,kind,other_id,x,y,radius,x1,y1\n";
}

void ViewRecorder::record(const SensorView& v) {
  // 17 significant digits: the test compares positions with the trajectories exactly.
  const auto prefix = fmt::format("{},{:.17g},{},{:.17g},{:.17g}", v.step, v.time_s, v.robot_id, v.self.x, v.self.y);
  out_ << prefix << fmt::format(",self,{},{:.17g},{:.17g},0,,\n", v.robot_id, v.self.x, v.self.y);
  for (const auto& r : v.robots) out_ << prefix << fmt::format(",robot,{},{:.17g},{:.17g},0,,\n", r.id, r.x, r.y);
  for (const auto& o : v.obstacles) {
    out_ << prefix << fmt::format(",obstacle,{},{:.17g},{:.17g},0,{:.17g},{:.17g}\n", o.piece, o.x0, o.y0, o.x1, o.y1);
  }
  for (const auto& t : v.threats) out_ << prefix << fmt::format(",threat,,{:.17g},{:.17g},0,,\n", t.x, t.y);
}

void ViewRecorder::flush() { out_.flush(); }

}  // namespace shoal::agent_app
