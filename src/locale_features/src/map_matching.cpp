#include "locale_features/map_matching.h"
#include "locale_core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fftw3.h>
#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace locale_features
{
/// FFTW plans for one transform size and response height. FFTW's planner is not thread-safe, running a
/// plan on other arrays of the same alignment is (OpenCV aligns every matrix to 64 bytes). FFTW_ESTIMATE:
/// the same plan, so the same rounding, on every run and machine of a kind. Double precision, as
/// cv::matchTemplate's own transforms of float images: in single precision the rounding of a
/// correlation is larger than the correlation of a nearly empty window (a room map's corner off the
/// room), whose normalised value then came out near 1 (NLB's rooms: 71 of 2850 pairs misaligned).
struct SpectrumPlans
{
  fftw_plan forward;  ///< size x size real -> size x (size / 2 + 1) complex
  fftw_plan columns;  ///< the inverse along every column of the half spectrum
  fftw_plan rows;     ///< then complex -> real along the response's rows only (a third of them)
};

namespace
{
int defaultThreshold(const std::string& sensor)
{
  return sensor == "vision" ? 1 : 8;
}

int margin(const MatchOptions& o)
{
  return o.max_shift_cells / 2;  // the image is padded and the template cropped by it: shifts up to twice it
}

std::vector<double> angles(const MatchOptions& o)
{
  std::vector<double> out;
  const int steps = static_cast<int>(std::floor(o.max_rotation_deg / o.rotation_step_deg + 1e-9));
  for (int k = -steps; k <= steps; ++k)
    out.push_back(k * o.rotation_step_deg);
  return out;
}

void checkOptions(const MatchOptions& o)
{
  if (o.sensors.empty())
    throw std::invalid_argument("map matching needs at least one sensor");
  if (std::find(o.sensors.begin(), o.sensors.end(), o.align_sensor) == o.sensors.end())
    throw std::invalid_argument("the alignment sensor '" + o.align_sensor + "' must be one of the compared sensors");
  if (!o.thresholds.empty() && o.thresholds.size() != o.sensors.size())
    throw std::invalid_argument("map matching: " + std::to_string(o.thresholds.size()) + " thresholds for " +
                                std::to_string(o.sensors.size()) + " sensors");
  if (!(o.max_rotation_deg >= 0.0) || !(o.rotation_step_deg > 0.0) || o.max_shift_cells < 2 ||
      !(o.blur_sigma_cells > 0.0))
    throw std::invalid_argument("map matching: max_rotation_deg >= 0, rotation_step_deg > 0, max_shift_cells >= 2 "
                                "and blur_sigma_cells > 0 are required");
  if (!(o.min_overlap >= 0.0 && o.min_overlap <= 1.0) || !(o.overlap_weight >= 0.0 && std::isfinite(o.overlap_weight)))
    throw std::invalid_argument("map matching: min_overlap in 0..1 and a finite overlap_weight >= 0 are required, "
                                "got " +
                                std::to_string(o.min_overlap) + " and " + std::to_string(o.overlap_weight));
}

double normalisedCorrelation(const cv::Mat& a, const cv::Mat& b)
{
  const double ab = a.dot(b), aa = a.dot(a), bb = b.dot(b);
  return aa > 0.0 && bb > 0.0 ? ab / std::sqrt(aa * bb) : 0.0;
}

size_t alignIndex(const MatchOptions& o)
{
  return static_cast<size_t>(std::find(o.sensors.begin(), o.sensors.end(), o.align_sensor) - o.sensors.begin());
}

/// The square a padded map and a template share for their transforms: wide enough that no shift of the
/// search wraps around.
int spectrumSize(const cv::Mat& padded)
{
  return cv::getOptimalDFTSize(std::max(padded.rows, padded.cols));
}

const SpectrumPlans& plansFor(int size, int response_rows)
{
  static std::mutex mutex;
  static std::map<std::pair<int, int>, SpectrumPlans> made;
  std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(size, response_rows);
  const auto it = made.find(key);
  if (it != made.end())
    return it->second;
  const int half = size / 2 + 1, n[1] = { size };
  double* real = fftw_alloc_real(static_cast<size_t>(size) * size);
  fftw_complex* spectrum = fftw_alloc_complex(static_cast<size_t>(size) * half);
  fftw_complex* columns = fftw_alloc_complex(static_cast<size_t>(size) * half);
  SpectrumPlans plans;
  plans.forward = fftw_plan_dft_r2c_2d(size, size, real, spectrum, FFTW_ESTIMATE);
  plans.columns =
      fftw_plan_many_dft(1, n, half, spectrum, nullptr, half, 1, columns, nullptr, half, 1, FFTW_BACKWARD, FFTW_ESTIMATE);
  plans.rows = fftw_plan_many_dft_c2r(1, n, response_rows, columns, nullptr, 1, half, real, nullptr, 1, size,
                                       FFTW_ESTIMATE);
  fftw_free(real);
  fftw_free(spectrum);
  fftw_free(columns);
  if (!plans.forward || !plans.columns || !plans.rows)
    throw std::runtime_error("map matching: FFTW made no plan for " + std::to_string(size) + " x " +
                             std::to_string(size) + " transforms");
  return made.emplace(key, plans).first->second;
}

fftw_complex* complexData(cv::Mat& m)
{
  return reinterpret_cast<fftw_complex*>(m.ptr<cv::Vec2d>());
}

cv::Mat spectrum(const cv::Mat& image, const SpectrumPlans& plans, int size)
{
  cv::Mat square = cv::Mat::zeros(size, size, CV_64F), out(size, size / 2 + 1, CV_64FC2);
  cv::Mat corner = square(cv::Rect(0, 0, image.cols, image.rows));
  image.convertTo(corner, CV_64F);
  fftw_execute_dft_r2c(plans.forward, square.ptr<double>(), complexData(out));
  return out;
}

/// Root of the sum of the padded map's squares under a template of that size, at every shift of the search.
cv::Mat windowNorm(const cv::Mat& padded, cv::Size templ)
{
  cv::Mat sum, squares;
  cv::integral(padded, sum, squares, CV_64F, CV_64F);
  cv::Mat out(padded.rows - templ.height + 1, padded.cols - templ.width + 1, CV_64F);
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x)
      out.at<double>(y, x) = std::sqrt(std::max(0.0, squares.at<double>(y + templ.height, x + templ.width) -
                                                         squares.at<double>(y, x + templ.width) -
                                                         squares.at<double>(y + templ.height, x) +
                                                         squares.at<double>(y, x)));
  return out;
}

/// Correlation over its norms, as cv::matchTemplate's TM_CCORR_NORMED does it: a value the rounding of
/// the transforms puts just past 1 is 1, one far past it (a window with almost nothing in it) is 0.
double normalised(double correlation, double norms)
{
  if (std::abs(correlation) < norms)
    return correlation / norms;
  return std::abs(correlation) < norms * 1.125 ? (correlation > 0 ? 1.0 : -1.0) : 0.0;
}

/// For the overlap-only similarity: the spectra of the blurred alignment map's squares and of its sensed
/// cells, padded (a's side) and per angle rotated and cropped (b's side).
void prepareSensed(const cv::Mat& image, const cv::Mat& sensed, const MatchOptions& options,
                   const std::vector<double>& rotations, cv::Point2f centre, cv::Rect crop, int size,
                   PreparedMaps* out)
{
  const int m = margin(options);
  cv::Mat padded;
  cv::copyMakeBorder(image.mul(image), padded, m, m, m, m, cv::BORDER_CONSTANT, 0);
  out->padded_square_spectrum = spectrum(padded, *out->plans, size);
  cv::copyMakeBorder(sensed, padded, m, m, m, m, cv::BORDER_CONSTANT, 0);
  out->padded_sensed_spectrum = spectrum(padded, *out->plans, size);
  out->sensed_cells = cv::sum(sensed)[0];
  for (double angle : rotations)
  {
    const cv::Mat turn = cv::getRotationMatrix2D(centre, angle, 1.0);
    cv::Mat r, q;
    cv::warpAffine(image, r, turn, image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    cv::warpAffine(sensed, q, turn, image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    const cv::Mat rotated = r(crop), cells = q(crop);
    out->rotated_square_spectrum.push_back(spectrum(rotated.mul(rotated), *out->plans, size));
    out->rotated_sensed_spectrum.push_back(spectrum(cells, *out->plans, size));
    out->rotated_sensed_cells.push_back(cv::sum(cells)[0]);
  }
}

/// The inverse transform of one spectrum times the other's conjugate: their correlation at every shift
/// (unscaled, the response's rows only).
void correlate(const cv::Mat& spectrum_a, const cv::Mat& spectrum_b, const SpectrumPlans& plans, cv::Mat& product,
               cv::Mat& columns, cv::Mat& correlation)
{
  const int values = spectrum_a.rows * spectrum_a.cols;
  const cv::Vec2d* x = spectrum_a.ptr<cv::Vec2d>();
  const cv::Vec2d* y = spectrum_b.ptr<cv::Vec2d>();
  cv::Vec2d* p = product.ptr<cv::Vec2d>();
  for (int i = 0; i < values; ++i)
    p[i] = { x[i][0] * y[i][0] + x[i][1] * y[i][1], x[i][1] * y[i][0] - x[i][0] * y[i][1] };
  fftw_execute_dft(plans.columns, complexData(product), complexData(columns));
  fftw_execute_dft_c2r(plans.rows, complexData(columns), correlation.ptr<double>());
}
}  // namespace

PreparedMaps prepareMaps(const std::map<std::string, locale_core::HimmGrid>& maps, const MatchOptions& options,
                         bool with_rotations)
{
  checkOptions(options);
  const auto align = maps.find(options.align_sensor);
  if (align == maps.end())
    throw std::invalid_argument("map matching: the map set has no '" + options.align_sensor + "' map to align by");
  const int width = align->second.width(), height = align->second.height();
  const int m = margin(options);
  if (width <= 2 * m + 2 || height <= 2 * m + 2)
    throw std::invalid_argument("map matching: a " + std::to_string(width) + " x " + std::to_string(height) +
                                " grid is too small for shifts of " + std::to_string(options.max_shift_cells) +
                                " cells");
  PreparedMaps out;
  const cv::Point2f centre((width - 1) / 2.0f, (height - 1) / 2.0f);
  const cv::Rect crop(m, m, width - 2 * m, height - 2 * m);
  const std::vector<double> rotations = with_rotations ? angles(options) : std::vector<double>();
  cv::Mat align_image, align_sensed;  // for the overlap-only similarity
  for (size_t s = 0; s < options.sensors.size(); ++s)
  {
    const std::string& sensor = options.sensors[s];
    const int threshold = options.thresholds.empty() ? defaultThreshold(sensor) : options.thresholds[s];
    const bool keep_sensed = options.sensed_overlap_only && sensor == options.align_sensor;
    cv::Mat image = cv::Mat::zeros(height, width, CV_32F), sensed;
    if (keep_sensed)
      sensed = cv::Mat::zeros(height, width, CV_32F);
    const auto it = maps.find(sensor);
    if (it != maps.end())  // a missing map compares as empty: similarity 0
    {
      const locale_core::HimmGrid& grid = it->second;
      if (grid.width() != width || grid.height() != height)
        throw std::invalid_argument("map matching: the '" + sensor + "' grid is " + std::to_string(grid.width()) +
                                    " x " + std::to_string(grid.height()) + ", the alignment map " +
                                    std::to_string(width) + " x " + std::to_string(height));
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
        {
          const int cv = grid.cells()[static_cast<size_t>(y) * width + x];
          if (cv >= threshold && cv > 0)
            image.at<float>(y, x) = cv / 15.0f;  // certainty-weighted: a wall seen often counts more
          if (keep_sensed && cv > 0)
            sensed.at<float>(y, x) = 1.0f;
        }
    }
    cv::GaussianBlur(image, image, cv::Size(0, 0), options.blur_sigma_cells);
    if (keep_sensed)
    {
      // Walls are the edge of what was sensed and the blur spreads them past it: so does the mask.
      const int reach = static_cast<int>(std::ceil(2.0 * options.blur_sigma_cells));
      cv::dilate(sensed, align_sensed,
                 cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * reach + 1, 2 * reach + 1)));
      align_image = image;
    }
    cv::Mat padded;
    cv::copyMakeBorder(image, padded, m, m, m, m, cv::BORDER_CONSTANT, 0);
    out.padded.push_back(padded);
    std::vector<cv::Mat> rotated;
    for (double angle : rotations)
    {
      cv::Mat r;
      cv::warpAffine(image, r, cv::getRotationMatrix2D(centre, angle, 1.0), image.size(), cv::INTER_LINEAR,
                     cv::BORDER_CONSTANT, 0);
      rotated.push_back(r(crop).clone());
    }
    out.rotated.push_back(std::move(rotated));
  }
  const size_t s_align = alignIndex(options);
  const cv::Mat& padded = out.padded[s_align];
  const int size = spectrumSize(padded);
  out.window_norm = windowNorm(padded, crop.size());
  out.plans = &plansFor(size, out.window_norm.rows);
  out.padded_spectrum = spectrum(padded, *out.plans, size);
  for (const cv::Mat& templ : out.rotated[s_align])
  {
    out.rotated_spectrum.push_back(spectrum(templ, *out.plans, size));
    out.rotated_norm.push_back(cv::countNonZero(templ) == 0 ? 0.0 : std::sqrt(templ.dot(templ)));
  }
  if (options.sensed_overlap_only)
    prepareSensed(align_image, align_sensed, options, rotations, centre, crop, size, &out);
  return out;
}

MatchResult matchMaps(const PreparedMaps& a, const PreparedMaps& b, const MatchOptions& options)
{
  const size_t sensors = options.sensors.size();
  if (a.padded.size() != sensors || b.rotated.size() != sensors)
    throw std::invalid_argument("map matching: map sets prepared with other options");
  const size_t s_align = alignIndex(options);
  const std::vector<double> rotations = angles(options);
  if (!a.plans || b.rotated_spectrum.size() != rotations.size() ||
      a.padded_spectrum.size() != b.rotated_spectrum[0].size())
    throw std::invalid_argument("map matching: map sets prepared with other options");
  double best = -1.0;
  size_t best_angle = 0;
  cv::Point best_at;
  const cv::Mat& window_norm = a.window_norm;
  const bool overlap_only = options.sensed_overlap_only;
  if (overlap_only && (a.padded_sensed_spectrum.empty() || b.rotated_sensed_spectrum.size() != rotations.size()))
    throw std::invalid_argument("map matching: map sets prepared with other options");
  const int size = a.padded_spectrum.rows;
  const SpectrumPlans& plans = *a.plans;  // made in prepareMaps: no planner lock in the pair loop
  const double unscale = 1.0 / (static_cast<double>(size) * size);  // FFTW's inverse is not normalised
  cv::Mat product(a.padded_spectrum.size(), CV_64FC2), columns(a.padded_spectrum.size(), CV_64FC2);
  cv::Mat correlation(window_norm.rows, size, CV_64F);
  cv::Mat squares_a, squares_b, shared;  // the overlap-only similarity's correlations
  if (overlap_only)
    for (cv::Mat* m : { &squares_a, &squares_b, &shared })
      m->create(window_norm.rows, size, CV_64F);
  for (size_t k = 0; k < rotations.size(); ++k)
  {
    if (b.rotated_norm[k] <= 0.0)
      continue;  // nothing of b left in view at this angle
    const double smaller = overlap_only ? std::min(a.sensed_cells, b.rotated_sensed_cells[k]) : 0.0;
    if (overlap_only && smaller <= 0.0)
      continue;
    correlate(a.padded_spectrum, b.rotated_spectrum[k], plans, product, columns, correlation);
    if (overlap_only)
    {
      // Each map's squares where the other sensed, and the cells both sensed, at every shift.
      correlate(a.padded_square_spectrum, b.rotated_sensed_spectrum[k], plans, product, columns, squares_a);
      correlate(a.padded_sensed_spectrum, b.rotated_square_spectrum[k], plans, product, columns, squares_b);
      correlate(a.padded_sensed_spectrum, b.rotated_sensed_spectrum[k], plans, product, columns, shared);
    }
    for (int y = 0; y < window_norm.rows; ++y)  // row-major first maximum, as cv::minMaxLoc finds it
      for (int x = 0; x < window_norm.cols; ++x)
      {
        double high;
        if (overlap_only)
        {
          const double share = shared.at<double>(y, x) * unscale / smaller;
          if (share < options.min_overlap)
            continue;
          const double norms = std::sqrt(std::max(0.0, squares_a.at<double>(y, x) * unscale) *
                                         std::max(0.0, squares_b.at<double>(y, x) * unscale));
          high = normalised(correlation.at<double>(y, x) * unscale, norms) *
                 std::pow(std::min(1.0, share), options.overlap_weight);
        }
        else
          high = normalised(correlation.at<double>(y, x) * unscale, window_norm.at<double>(y, x) * b.rotated_norm[k]);
        if (high > best)
        {
          best = high;
          best_angle = k;
          best_at = { x, y };
        }
      }
  }
  MatchResult out;
  out.similarity.assign(sensors, 0.0);
  if (best < 0.0)
    return out;
  const int m = margin(options);
  out.rotation_deg = -rotations[best_angle];  // OpenCV's angle turns the image frame, whose rows run down
  out.shift_x = best_at.x - 2 * m;
  out.shift_y = best_at.y - 2 * m;
  for (size_t s = 0; s < sensors; ++s)
  {
    const cv::Mat& templ = b.rotated[s].at(best_angle);
    const cv::Mat window = a.padded[s](cv::Rect(best_at.x, best_at.y, templ.cols, templ.rows));
    out.similarity[s] = s == s_align ? best : normalisedCorrelation(window, templ);
    out.similarity[s] = std::clamp(out.similarity[s], 0.0, 1.0);
  }
  return out;
}

MatchResult matchTemplateAlignment(const PreparedMaps& a, const PreparedMaps& b, const MatchOptions& options)
{
  const size_t s_align = alignIndex(options);
  const std::vector<double> rotations = angles(options);
  MatchResult out;
  double best = -1.0;
  cv::Mat response;
  for (size_t k = 0; k < rotations.size(); ++k)
  {
    const cv::Mat& templ = b.rotated[s_align].at(k);
    if (cv::countNonZero(templ) == 0)
      continue;
    cv::matchTemplate(a.padded[s_align], templ, response, cv::TM_CCORR_NORMED);
    double high = 0.0;
    cv::Point at;
    cv::minMaxLoc(response, nullptr, &high, nullptr, &at);
    if (high > best)
    {
      best = high;
      out.rotation_deg = -rotations[k];
      out.shift_x = at.x - 2 * margin(options);
      out.shift_y = at.y - 2 * margin(options);
    }
  }
  out.similarity = { std::clamp(best, 0.0, 1.0) };
  return out;
}

double matchDistance(const PreparedMaps& a, const PreparedMaps& b, const MatchOptions& options,
                     const std::vector<double>& weights)
{
  if (!weights.empty() && weights.size() != options.sensors.size())
    throw std::invalid_argument("map matching: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(options.sensors.size()) + " sensors");
  const MatchResult r = matchMaps(a, b, options);
  double d = 0.0;
  for (size_t s = 0; s < r.similarity.size(); ++s)
    d += (weights.empty() ? 1.0 : weights[s]) * (1.0 - r.similarity[s]);
  return d;
}

cv::Mat matchDistanceMatrix(const std::vector<PreparedMaps>& sets, const MatchOptions& options,
                            const std::vector<double>& weights, const std::function<void(int, int)>& progress)
{
  const size_t sensors = options.sensors.size();
  if (!weights.empty() && weights.size() != sensors)
    throw std::invalid_argument("map matching: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(sensors) + " sensors");
  const int n = static_cast<int>(sets.size());
  cv::Mat distance = cv::Mat::zeros(n, n, CV_64F);
  std::atomic<int> done_rows{ 0 };
  locale_core::parallelFor(n, [&](int i, bool on_calling_thread) {
    for (int j = i + 1; j < n; ++j)  // each thread writes its own rows' cells
      distance.at<double>(i, j) = distance.at<double>(j, i) = matchDistance(sets[i], sets[j], options, weights);
    ++done_rows;
    if (on_calling_thread && progress)
      progress(done_rows, n);
  });
  if (progress)
    progress(n, n);
  return distance;
}

}  // namespace locale_features
