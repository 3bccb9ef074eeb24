#include <algorithm>
#include <cmath>
#include <cstdint>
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

/// Wall surfaces along every boundary between a wall pixel and a free one, merged into runs; `free_side`
/// gets each wall's unit normal towards its free pixels.
std::vector<Surface> boundaryWalls(const cv::Mat& occupied, const ImageWorldOptions& o, std::vector<Vec2>& free_side)
{
  const int h = occupied.rows, w = occupied.cols;
  auto wall = [&](int r, int c) { return r >= 0 && c >= 0 && r < h && c < w && occupied.at<uint8_t>(r, c) != 0; };
  auto x_at = [&](int c) { return o.origin_x + c * o.resolution; };
  auto y_at = [&](int r) { return o.origin_y + (h - r) * o.resolution; };  // row 0 at the top
  std::vector<Surface> walls;
  auto add = [&](const char* tag, Vec2 a, Vec2 b, Vec2 normal) {
    Surface s;
    s.id = std::string(tag) + std::to_string(walls.size());
    s.points = { a, b };
    s.height = o.wall_height;
    walls.push_back(s);
    free_side.push_back(normal);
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
      // Row r lies below the line: a wall there leaves the free side above.
      add("h", { x_at(c), y_at(r) }, { x_at(end), y_at(r) }, { 0.0, wall(r, c) ? 1.0 : -1.0 });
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
      add("v", { x_at(c), y_at(r) }, { x_at(c), y_at(end) }, { wall(r, c) ? -1.0 : 1.0, 0.0 });
      r = end;
    }
  return walls;
}

/// splitmix64: a small generator whose draws are the same on every platform (the standard library's
/// distributions are not), so a plan gives the same world everywhere.
class TextureRandom
{
public:
  explicit TextureRandom(std::uint64_t state) : state_(state) {}
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

private:
  std::uint64_t next()
  {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

std::uint64_t mixHash(std::uint64_t h, std::uint64_t value)
{
  for (int k = 0; k < 8; ++k)  // FNV-1a over the value's bytes
  {
    h ^= (value >> (8 * k)) & 0xffU;
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t mixHash(std::uint64_t h, const std::string& text)
{
  for (unsigned char c : text)
  {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t centimetres(double metres)
{
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::llround(metres * 100.0)));
}

/// Posters on a wall of `length` m: bands 0.4-1.0 m wide, 0.3 m clear of its ends and 0.2 m of each other,
/// each dark or bright against the paint.
std::vector<IntensityBand> posters(TextureRandom& rng, double length, double paint, int most)
{
  std::vector<IntensityBand> out;
  const double tones[] = { 0.12, 0.25, 0.85, 0.95 };
  for (int attempt = 0; attempt < 20 && static_cast<int>(out.size()) < most; ++attempt)
  {
    const double width = rng.uniform(0.4, 1.0), from = rng.uniform(0.3, length - 0.3 - width);
    double tone = tones[static_cast<int>(rng.uniform() * 4.0) % 4];
    if (std::abs(tone - paint) < 0.25)
      tone = paint < 0.5 ? 0.95 : 0.12;
    if (from < 0.3 || from + width > length - 0.3 || std::any_of(out.begin(), out.end(), [&](const IntensityBand& b) {
          return from < b.to + 0.2 && from + width > b.from - 0.2;
        }))
      continue;
    out.push_back({ from, from + width, tone });
  }
  std::sort(out.begin(), out.end(), [](const IntensityBand& a, const IntensityBand& b) { return a.from < b.from; });
  return out;
}

/// What the cameras see on a plan's walls (ImageWorldOptions::texture_seed): each room's walls painted
/// one shade of its own with posters on them, the space outside every room (corridors, halls) one shade
/// with notice boards, and a dark frame beside each doorway, as in the default world. Every wall's draws
/// come from the seed, its room's id and its end points, so a change elsewhere in the plan leaves it as it was.
void textureWalls(std::vector<Surface>& walls, const std::vector<Vec2>& free_side, const std::vector<Room>& rooms,
                  const std::vector<Doorway>& doorways, std::uint64_t seed)
{
  constexpr double kFrameWidth = 0.12, kFrameTone = 0.12, kJambReach = 0.15, kCorridorPaint = 0.55;
  const std::uint64_t base = mixHash(14695981039346656037ULL, seed);
  for (size_t k = 0; k < walls.size(); ++k)
  {
    Surface& wall = walls[k];
    const Vec2 a = wall.points.front(), b = wall.points.back();
    const double length = (b - a).norm();
    const Vec2 probe = (a + b) * 0.5 + free_side[k] * 0.15;
    const auto room = std::find_if(rooms.begin(), rooms.end(), [&](const Room& r) { return pointInPolygon(probe, r.polygon); });
    const std::string region = room == rooms.end() ? std::string() : room->id;
    std::uint64_t key = mixHash(base, region);
    TextureRandom shade(key);
    for (double v : { a.x, a.y, b.x, b.y })
      key = mixHash(key, centimetres(v));
    TextureRandom rng(key);
    std::vector<IntensityBand> bands;
    if (room != rooms.end())
    {
      wall.intensity = shade.uniform(0.35, 0.75);
      // Most walls of a room carry something; one in four is bare.
      if (length >= 1.2 && rng.uniform() >= 0.25)
        bands = posters(rng, length, wall.intensity, 1 + static_cast<int>(rng.uniform() * std::max(1.0, (length - 0.4) / 1.8)));
    }
    else
    {
      wall.intensity = kCorridorPaint;
      if (length >= 3.0 && rng.uniform() < 0.5)
      {
        const double from = rng.uniform(0.5, length - 1.3);
        bands.push_back({ from, from + 0.8, 0.8 });  // a notice board
      }
    }
    // Door frames first: intensityAt takes the first band that holds a point.
    std::vector<IntensityBand> frames;
    for (const Doorway& d : doorways)
      for (const Vec2& jamb : { d.a, d.b })
      {
        if ((a - jamb).norm() <= kJambReach)
          frames.push_back({ 0.0, std::min(kFrameWidth, length), kFrameTone });
        if ((b - jamb).norm() <= kJambReach)
          frames.push_back({ std::max(0.0, length - kFrameWidth), length, kFrameTone });
      }
    frames.insert(frames.end(), bands.begin(), bands.end());
    wall.bands = frames;
  }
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
  std::vector<Vec2> free_side;
  std::vector<Surface> surfaces = boundaryWalls(occupied, o, free_side);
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
  if (o.texture_seed != 0)
    textureWalls(surfaces, free_side, rooms, doorways, o.texture_seed);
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
