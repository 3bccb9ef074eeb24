#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "locale_world/world_io.h"

namespace locale_world
{
namespace
{
cv::Mat readGrey(const std::string& path, const char* what)
{
  cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);  // RGB and RGBA plans become grey
  if (image.empty())
    throw std::runtime_error(path + ": cannot read the " + std::string(what) + " image");
  return image;
}

/// Wall surfaces along every boundary between a wall pixel and a free one, merged into runs.
std::vector<Surface> boundaryWalls(const cv::Mat& occupied, const ImageWorldOptions& o)
{
  const int h = occupied.rows, w = occupied.cols;
  auto wall = [&](int r, int c) { return r >= 0 && c >= 0 && r < h && c < w && occupied.at<uint8_t>(r, c) != 0; };
  auto x_at = [&](int c) { return o.origin_x + c * o.resolution; };
  auto y_at = [&](int r) { return o.origin_y + (h - r) * o.resolution; };  // row 0 at the top
  std::vector<Surface> walls;
  auto add = [&](const char* tag, Vec2 a, Vec2 b) {
    Surface s;
    s.id = std::string(tag) + std::to_string(walls.size());
    s.points = { a, b };
    s.height = o.wall_height;
    walls.push_back(s);
  };
  for (int r = 0; r <= h; ++r)  // the line between rows r - 1 and r
    for (int c = 0; c < w;)
    {
      if (wall(r - 1, c) == wall(r, c))
      {
        ++c;
        continue;
      }
      int end = c;
      while (end < w && wall(r - 1, end) != wall(r, end) && wall(r, end) == wall(r, c))
        ++end;
      add("h", { x_at(c), y_at(r) }, { x_at(end), y_at(r) });
      c = end;
    }
  for (int c = 0; c <= w; ++c)  // the line between columns c - 1 and c
    for (int r = 0; r < h;)
    {
      if (wall(r, c - 1) == wall(r, c))
      {
        ++r;
        continue;
      }
      int end = r;
      while (end < h && wall(end, c - 1) != wall(end, c) && wall(end, c) == wall(r, c))
        ++end;
      add("v", { x_at(c), y_at(r) }, { x_at(c), y_at(end) });
      r = end;
    }
  return walls;
}
}  // namespace

World loadWorldFromImages(const std::string& occupancy_path, const std::string& label_path,
                          const ImageWorldOptions& o)
{
  // A pixel of a floor plan is a millimetre to ten metres: beyond, a corrupt or mistyped value (inf, 1e308,
  // 1e-300) whose walls would be non-finite points.
  if (!(o.resolution >= 1e-3 && o.resolution <= 10.0))
    throw std::invalid_argument("image world: resolution must be within 0.001..10 m a pixel, got " +
                                std::to_string(o.resolution));
  if (!std::isfinite(o.origin_x) || !std::isfinite(o.origin_y) || !(o.wall_height > 0.0 && o.wall_height <= 100.0))
    throw std::invalid_argument("image world: the origin must be finite and the wall height within (0, 100] m");
  const cv::Mat plan = readGrey(occupancy_path, "occupancy");
  const cv::Mat occupied = plan < o.occupied_below;
  std::vector<Surface> surfaces = boundaryWalls(occupied, o);
  std::vector<Room> rooms;
  std::vector<Doorway> doorways;
  std::vector<std::string> notes;
  const int h = plan.rows;
  auto to_world = [&](double c, double r) { return Vec2{ o.origin_x + c * o.resolution, o.origin_y + (h - r) * o.resolution }; };

  if (!label_path.empty())
  {
    const cv::Mat labels_image = readGrey(label_path, "room label");
    if (labels_image.size() != plan.size())
      throw std::runtime_error(label_path + ": " + std::to_string(labels_image.cols) + " x " +
                               std::to_string(labels_image.rows) + " pixels, the occupancy image has " +
                               std::to_string(plan.cols) + " x " + std::to_string(plan.rows));
    cv::Mat room_pixels = labels_image >= 250, room_of, stats, centroids;
    const int count = cv::connectedComponentsWithStats(room_pixels, room_of, stats, centroids, 4, CV_32S);
    std::vector<int> room_index(count, -1);
    for (int k = 1; k < count; ++k)
    {
      if (stats.at<int>(k, cv::CC_STAT_AREA) < o.min_room_pixels)
        continue;
      std::vector<std::vector<cv::Point>> contours;
      cv::findContours(room_of == k, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
      if (contours.empty())
        continue;
      std::vector<cv::Point> outline;
      cv::approxPolyDP(contours.front(), outline, 1.5, true);
      Room room;
      room.id = "room" + std::to_string(k);
      room.name = "Room " + std::to_string(k);
      for (const cv::Point& p : outline)
        room.polygon.push_back(to_world(p.x + 0.5, p.y + 0.5));
      if (room.polygon.size() < 3)
        continue;
      if (polygonDiameter(room.polygon) > 20.0)
      {
        notes.push_back(room.id + " is more than 20 m across: left out");
        continue;
      }
      room_index[k] = static_cast<int>(rooms.size());
      rooms.push_back(room);
    }
    // Doorways: thin lines of the label image across free space of the plan. Most plans draw them dark;
    // some (office_a, office_b) draw them grey, so a room that no dark line opens gets a second look at
    // every label pixel short of white in free space (not all plans at once: that grey merges with the
    // anti-aliasing of dark lines beside it into other lines, NLB's doorways among them).
    auto findDoorways = [&](const cv::Mat& door_pixels, bool doorless_rooms_only) {
      std::vector<bool> had_door(rooms.size());
      for (size_t i = 0; i < rooms.size(); ++i)
        had_door[i] = !rooms[i].doors.empty();
      cv::Mat door_of, door_stats, door_centres;
      const int doors = cv::connectedComponentsWithStats(door_pixels, door_of, door_stats, door_centres, 8, CV_32S);
      for (int k = 1; k < doors; ++k)
      {
        if (door_stats.at<int>(k, cv::CC_STAT_AREA) < 3)
          continue;
        std::vector<cv::Point2d> pts;
        for (int r = door_stats.at<int>(k, cv::CC_STAT_TOP); r < door_stats.at<int>(k, cv::CC_STAT_TOP) +
                                                                  door_stats.at<int>(k, cv::CC_STAT_HEIGHT); ++r)
          for (int c = door_stats.at<int>(k, cv::CC_STAT_LEFT); c < door_stats.at<int>(k, cv::CC_STAT_LEFT) +
                                                                    door_stats.at<int>(k, cv::CC_STAT_WIDTH); ++c)
            if (door_of.at<int>(r, c) == k)
              pts.emplace_back(c + 0.5, r + 0.5);
        // The line's direction is its principal axis; its ends the extreme projections.
        cv::Mat data(static_cast<int>(pts.size()), 2, CV_64F);
        for (size_t i = 0; i < pts.size(); ++i)
        {
          data.at<double>(static_cast<int>(i), 0) = pts[i].x;
          data.at<double>(static_cast<int>(i), 1) = pts[i].y;
        }
        const cv::PCA pca(data, cv::Mat(), cv::PCA::DATA_AS_ROW);
        const cv::Point2d mean(pca.mean.at<double>(0), pca.mean.at<double>(1));
        const cv::Point2d axis(pca.eigenvectors.at<double>(0, 0), pca.eigenvectors.at<double>(0, 1));
        double lo = 1e9, hi = -1e9;
        for (const auto& p : pts)
        {
          const double t = (p - mean).dot(axis);
          lo = std::min(lo, t - 0.5);
          hi = std::max(hi, t + 0.5);
        }
        const Vec2 a = to_world(mean.x + lo * axis.x, mean.y + lo * axis.y);
        const Vec2 b = to_world(mean.x + hi * axis.x, mean.y + hi * axis.y);
        const double width = (b - a).norm();
        if (width < 0.4 || width > 3.0)
          continue;  // not a doorway: a fragment, or a long dividing line
        // The rooms on either side, 0.4 m off the line.
        const Vec2 mid = (a + b) * 0.5, along = (b - a) * (1.0 / width), normal{ -along.y, along.x };
        std::vector<int> sides;  // indices into rooms
        for (double side : { 1.0, -1.0 })
        {
          const Vec2 probe = mid + normal * (0.4 * side);
          const int c = static_cast<int>((probe.x - o.origin_x) / o.resolution);
          const int r = static_cast<int>(h - (probe.y - o.origin_y) / o.resolution);
          if (r < 0 || c < 0 || r >= h || c >= plan.cols)
            continue;
          const int label = room_of.at<int>(r, c);
          if (label <= 0 || room_index[label] < 0 ||
              !pointInPolygon(mid + normal * (0.3 * side), rooms[room_index[label]].polygon))
            continue;
          if (doorless_rooms_only && had_door[room_index[label]])
            continue;
          sides.push_back(room_index[label]);
        }
        if (sides.size() == 2 && sides[0] == sides[1])
          sides.pop_back();  // a line within one room
        if (sides.empty())
          continue;
        // One doorway, one locale, listed by the rooms on both sides; it opens into (its frame's y points
        // into) the smaller of the two, where the robot passing it sees most of the room.
        if (sides.size() == 2 && polygonArea(rooms[sides[1]].polygon) < polygonArea(rooms[sides[0]].polygon))
          std::swap(sides[0], sides[1]);
        const Doorway d{ "door" + std::string(doorless_rooms_only ? "g" : "") + std::to_string(k), a, b,
                         rooms[sides[0]].id, true };
        for (int i : sides)
          rooms[i].doors.push_back(d.id);
        doorways.push_back(d);
      }
    };
    findDoorways((labels_image < 128) & (plan > 250), false);
    if (std::any_of(rooms.begin(), rooms.end(), [](const Room& r) { return r.doors.empty(); }))
      findDoorways((labels_image < 250) & (plan > 250), true);
    // A room without a doorway has no locale frame.
    std::vector<Room> with_doors;
    for (const Room& r : rooms)
      if (r.doors.empty())
        notes.push_back(r.id + " has no doorway in the label image: left out");
      else
        with_doors.push_back(r);
    rooms = with_doors;
  }
  try
  {
    World world(std::filesystem::path(occupancy_path).stem().string(), surfaces, rooms, doorways);
    for (const std::string& n : notes)
      world.addWarning(n);
    return world;
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(occupancy_path + ": " + e.what());
  }
}

}  // namespace locale_world
