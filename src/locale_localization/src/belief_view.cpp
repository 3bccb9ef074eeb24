#include "locale_localization/belief_view.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace locale_localization
{
sensor_msgs::Image beliefBarChart(const locale_msgs::LocaleBelief& b, const locale_topology::LocaleDatabase& db)
{
  const int n = static_cast<int>(b.probabilities.size()), bar = 28, height = 220, base = 190;
  cv::Mat img(height, std::max(1, n) * bar + 20, CV_8UC3, cv::Scalar(30, 30, 30));
  for (int i = 0; i < n; ++i)
  {
    const bool door = db.locales()[i].type == locale_topology::LocaleType::kDoor;
    const int top = base - static_cast<int>(std::lround(170.0 * b.probabilities[i]));
    const cv::Scalar colour = door ? cv::Scalar(230, 120, 40) : cv::Scalar(60, 200, 60);  // BGR
    cv::rectangle(img, cv::Point(10 + i * bar + 3, top), cv::Point(10 + (i + 1) * bar - 3, base), colour, cv::FILLED);
    std::string label = db.locales()[i].id;
    label = label.substr(label.find('_') + 1);
    cv::putText(img, label.substr(0, 5), cv::Point(10 + i * bar + 1, base + 14), cv::FONT_HERSHEY_PLAIN, 0.7,
                cv::Scalar(220, 220, 220));
  }
  cv::putText(img, "belief: " + b.most_likely, cv::Point(12, 16), cv::FONT_HERSHEY_PLAIN, 1.0,
              cv::Scalar(255, 255, 255));
  sensor_msgs::Image msg;
  msg.header = b.header;
  msg.height = img.rows;
  msg.width = img.cols;
  msg.encoding = "bgr8";
  msg.step = static_cast<uint32_t>(img.step);
  msg.data.assign(img.data, img.data + img.total() * img.elemSize());
  return msg;
}

}  // namespace locale_localization
