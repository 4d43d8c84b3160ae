#include "tools/corca/render.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "common/map/input_error.h"
#include "common/protocol/messages.h"
#include "io/flags/output_flags.h"
#include "io/output_file.h"
#include "io/record_io.h"

namespace corca::cli {
namespace {

struct Rgb {
  double r, g, b;
};

// Hue per agent so neighbouring ids are told apart.
Rgb agentColour(int id) {
  const double h = std::fmod(id * 0.618033988749895, 1.0) * 6.0;
  const double x = 1.0 - std::fabs(std::fmod(h, 2.0) - 1.0);
  const double s = 0.75;
  const double v = 0.85;
  Rgb c{0, 0, 0};
  switch (static_cast<int>(h)) {
    case 0:
      c = {1, x, 0};
      break;
    case 1:
      c = {x, 1, 0};
      break;
    case 2:
      c = {0, 1, x};
      break;
    case 3:
      c = {0, x, 1};
      break;
    case 4:
      c = {x, 0, 1};
      break;
    default:
      c = {1, 0, x};
      break;
  }
  return {v * (1 - s + s * c.r), v * (1 - s + s * c.g), v * (1 - s + s * c.b)};
}

Rgb modeColour(std::uint8_t mode) {
  switch (static_cast<AgentMode>(mode)) {
    case AgentMode::kOrca:
      return {0.15, 0.45, 0.85};
    case AgentMode::kDrift:
      return {0.95, 0.6, 0.1};
    case AgentMode::kMapf:
      return {0.6, 0.2, 0.75};
    case AgentMode::kParked:
      return {0.2, 0.65, 0.3};
  }
  return {0.5, 0.5, 0.5};
}

}  // namespace

void renderRecord(const std::string& recordPath, const std::string& outPath,
                  const RenderOptions& options) {
  flags::checkPicturePath({"picture", outPath});
  std::vector<std::vector<float>> trails;
  proto::RecordFrame shown;
  bool haveFrame = false;
  std::int64_t lastStep = -1;
  const proto::RecordHeader header = io::readRecord(recordPath, [&](const proto::RecordFrame& f) {
    lastStep = f.step();
    if (options.frame >= 0 && f.step() > options.frame) return;
    if (trails.empty()) trails.resize(static_cast<std::size_t>(f.positions_size() / 2));
    for (std::size_t i = 0; i < trails.size(); ++i) {
      trails[i].push_back(f.positions(static_cast<int>(2 * i)));
      trails[i].push_back(f.positions(static_cast<int>(2 * i + 1)));
    }
    shown = f;
    haveFrame = true;
  });
  if (!haveFrame)
    throw InputError(recordPath, 0, "no frame at or before step " + std::to_string(options.frame));
  // Past the end is a mistake, not a request for the last frame: say where the record ends.
  if (options.frame > lastStep)
    throw InputError(recordPath, 0,
                     "step " + std::to_string(options.frame) + " is past the record's last step " +
                         std::to_string(lastStep));

  const double cell = header.cell_size();
  const int w = header.map_width();
  const int h = header.map_height();
  const double scale = std::clamp(1200.0 / std::max(w, h), 4.0, 16.0) / cell;  // pixels per metre
  const double titleHeight = 24.0;
  const double width = w * cell * scale;
  const double height = h * cell * scale + titleHeight;

  const bool svg = outPath.ends_with(".svg");
  // Drawn into a temporary file and renamed once complete and checked.
  io::OutputFile out(outPath);
  cairo_surface_t* surface =
      svg ? cairo_svg_surface_create(out.tempPath().c_str(), width, height)
          : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(width)),
                                       static_cast<int>(std::ceil(height)));
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surfaceGuard(
      surface, cairo_surface_destroy);
  cairo_t* cr = cairo_create(surface);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> crGuard(cr, cairo_destroy);

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 14);
  cairo_move_to(cr, 6, 17);
  int parked = 0;
  for (char m : shown.modes()) parked += static_cast<AgentMode>(m) == AgentMode::kParked ? 1 : 0;
  const std::string title = header.algo() + " on " + header.map() + "  agents " +
                            std::to_string(header.agents()) + "  step " +
                            std::to_string(shown.step()) + "  parked " + std::to_string(parked);
  cairo_show_text(cr, title.c_str());

  cairo_translate(cr, 0, titleHeight);
  cairo_scale(cr, scale, scale);

  cairo_set_source_rgb(cr, 0.25, 0.25, 0.28);
  const std::string& blocked = header.blocked();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (blocked[static_cast<std::size_t>(y * w + x)])
        cairo_rectangle(cr, x * cell, y * cell, cell, cell);
  cairo_fill(cr);

  // Corridors (records since they carry them), faintly, so a picture shows where agents queue.
  cairo_set_source_rgba(cr, 0.9, 0.78, 0.24, 0.3);
  for (const proto::CellList& corridor : header.corridors())
    for (const int c : corridor.cells())
      if (c >= 0 && c < w * h) cairo_rectangle(cr, (c % w) * cell, (c / w) * cell, cell, cell);
  cairo_fill(cr);

  const double radius = header.config().radius();
  const double px = 1.0 / scale;  // one pixel in metres
  if (options.trails) {
    cairo_set_line_width(cr, 1.2 * px);
    for (std::size_t i = 0; i < trails.size(); ++i) {
      const Rgb c = agentColour(static_cast<int>(i));
      cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.55);
      cairo_move_to(cr, trails[i][0], trails[i][1]);
      for (std::size_t k = 2; k + 1 < trails[i].size(); k += 2)
        cairo_line_to(cr, trails[i][k], trails[i][k + 1]);
      cairo_stroke(cr);
    }
  }
  cairo_set_line_width(cr, 1.5 * px);
  for (int i = 0; i < header.agents(); ++i) {
    const Rgb c = agentColour(i);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    const double gx = header.goals(2 * i);
    const double gy = header.goals(2 * i + 1);
    const double k = 0.25 * cell;
    cairo_move_to(cr, gx - k, gy - k);
    cairo_line_to(cr, gx + k, gy + k);
    cairo_move_to(cr, gx - k, gy + k);
    cairo_line_to(cr, gx + k, gy - k);
    cairo_stroke(cr);
  }
  for (int i = 0; i < header.agents(); ++i) {
    const double x = shown.positions(2 * i);
    const double y = shown.positions(2 * i + 1);
    const Rgb c = modeColour(static_cast<std::uint8_t>(shown.modes()[static_cast<std::size_t>(i)]));
    cairo_arc(cr, x, y, radius, 0, 2 * M_PI);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
    cairo_stroke(cr);
  }
  // Agents in contact since the previous frame, ringed as in the replay page.
  cairo_set_source_rgb(cr, 0.88, 0.06, 0.06);
  cairo_set_line_width(cr, 3 * px);
  for (const int i : shown.contacts()) {
    if (i < 0 || i >= header.agents()) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, shown.positions(2 * i), shown.positions(2 * i + 1), radius + 2 * px, 0, 2 * M_PI);
  }
  cairo_stroke(cr);

  cairo_surface_flush(surface);
  if (!svg && cairo_surface_write_to_png(surface, out.tempPath().c_str()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot write picture " + outPath);
  }
  crGuard.reset();
  // An SVG surface writes as it goes and last when finished; its status is the only report of
  // a failed write (a full disk, a missing directory).
  cairo_surface_finish(surface);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write picture " + outPath + ": " +
                             cairo_status_to_string(cairo_surface_status(surface)));
  surfaceGuard.reset();
  out.commit();
}

}  // namespace corca::cli
