#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/buffer_core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "locale_mapping/camera_stream.h"
#include "locale_mapping/msg_conversion.h"

using namespace locale_mapping;

TEST(MsgConversion, OccupancyGridCarriesGeometryAndDocumentedValues)
{
  locale_core::HimmGrid grid;
  grid.set(locale_core::CellIndex{ 0, 0 }, 1);
  grid.set(locale_core::CellIndex{ 1, 0 }, 15);
  grid.set(locale_core::CellIndex{ 0, 1 }, 8);
  const auto msg = toOccupancyGrid(grid, "locale", ros::Time(12.5));
  EXPECT_EQ(msg.header.frame_id, "locale");
  EXPECT_EQ(msg.info.width, 100u);
  EXPECT_EQ(msg.info.height, 100u);
  EXPECT_FLOAT_EQ(msg.info.resolution, 0.2f);
  EXPECT_DOUBLE_EQ(msg.info.origin.position.x, -10.0);
  EXPECT_DOUBLE_EQ(msg.info.origin.orientation.w, 1.0);
  EXPECT_EQ(msg.data[0], 0);      // CV 1: sensed free
  EXPECT_EQ(msg.data[1], 100);    // CV 15
  EXPECT_EQ(msg.data[100], 50);   // row 1, CV 8
  EXPECT_EQ(msg.data[2], -1);     // never sensed
}

TEST(MsgConversion, RoundTripIsExact)
{
  locale_core::GridGeometry g;
  g.width = 7;
  g.height = 5;
  g.origin_x = 1.4;
  g.origin_y = -0.6;
  locale_core::HimmGrid grid(g);
  for (int i = 0; i < 35; ++i)
    grid.set(locale_core::CellIndex{ i % 7, i / 7 }, static_cast<uint8_t>(i % 16));
  const auto back = fromOccupancyGrid(toOccupancyGrid(grid, "odom", ros::Time(1)));
  EXPECT_TRUE(back == grid);
}

TEST(MsgConversion, RejectsInconsistentMessages)
{
  auto msg = toOccupancyGrid(locale_core::HimmGrid(), "odom", ros::Time(1));
  msg.data.pop_back();
  EXPECT_THROW(fromOccupancyGrid(msg), std::invalid_argument);
  msg = toOccupancyGrid(locale_core::HimmGrid(), "odom", ros::Time(1));
  msg.data[5] = 120;
  EXPECT_THROW(fromOccupancyGrid(msg), std::invalid_argument);
  msg.data[5] = 0;
  msg.info.origin.orientation.z = 0.38;
  EXPECT_THROW(fromOccupancyGrid(msg), std::invalid_argument);
}

TEST(MsgConversion, Pose2DFromTransform)
{
  geometry_msgs::Transform t;
  t.translation.x = 1.5;
  t.translation.y = -2.0;
  tf2::Quaternion q;
  q.setRPY(0, 0, 0.75);
  t.rotation.x = q.x();
  t.rotation.y = q.y();
  t.rotation.z = q.z();
  t.rotation.w = q.w();
  const auto pose = toPose2D(t);
  EXPECT_DOUBLE_EQ(pose.x, 1.5);
  EXPECT_DOUBLE_EQ(pose.y, -2.0);
  EXPECT_NEAR(pose.theta, 0.75, 1e-12);
}

TEST(MsgConversion, OpticalFrameHeadingIsItsZAxis)
{
  // An optical frame under a camera body frame facing +90 deg: RPY(-pi/2, 0, -pi/2) then yaw pi/2.
  tf2::Quaternion body, optical;
  body.setRPY(0, 0, M_PI / 2);
  optical.setRPY(-M_PI / 2, 0.0, -M_PI / 2);
  const tf2::Quaternion q = body * optical;
  geometry_msgs::Transform t;
  t.translation.x = 0.5;
  t.rotation.x = q.x();
  t.rotation.y = q.y();
  t.rotation.z = q.z();
  t.rotation.w = q.w();
  const auto pose = toOpticalPose2D(t);
  EXPECT_NEAR(pose.theta, M_PI / 2, 1e-9);
  EXPECT_DOUBLE_EQ(pose.x, 0.5);
}

TEST(MsgConversion, CompressedImagesDecodeToTheImageTheyWere)
{
  cv::Mat grey(16, 64, CV_8UC1);
  for (int v = 0; v < grey.rows; ++v)
    for (int u = 0; u < grey.cols; ++u)
      grey.at<uint8_t>(v, u) = static_cast<uint8_t>(u * 4 + v);
  sensor_msgs::CompressedImage compressed;
  compressed.header.stamp = ros::Time(7.25);
  compressed.header.frame_id = "camera_left_optical";
  compressed.format = "mono8; png compressed ";
  ASSERT_TRUE(cv::imencode(".png", grey, compressed.data));
  sensor_msgs::Image image;
  std::string problem;
  ASSERT_TRUE(decompress(compressed, &image, &problem)) << problem;
  EXPECT_EQ(image.header.stamp, compressed.header.stamp);
  EXPECT_EQ(image.header.frame_id, "camera_left_optical");
  EXPECT_EQ(image.encoding, "mono8");
  ASSERT_EQ(image.width, 64u);
  ASSERT_EQ(image.height, 16u);
  std::vector<uint8_t> pixels;
  ASSERT_TRUE(toGrey(image, &pixels));
  EXPECT_TRUE(std::equal(pixels.begin(), pixels.end(), grey.data));

  // A colour JPEG decodes to bgr8, which toGrey takes as it takes a raw one.
  cv::Mat colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  compressed.format = "bgr8; jpeg compressed bgr8";
  ASSERT_TRUE(cv::imencode(".jpg", colour, compressed.data));
  ASSERT_TRUE(decompress(compressed, &image, &problem)) << problem;
  EXPECT_EQ(image.encoding, "bgr8");
  EXPECT_TRUE(toGrey(image, &pixels));

  compressed.data = { 1, 2, 3, 4, 5 };
  EXPECT_FALSE(decompress(compressed, &image, &problem));
  EXPECT_NE(problem.find("does not decode"), std::string::npos) << problem;
  compressed.data.clear();
  EXPECT_FALSE(decompress(compressed, &image, &problem));
  EXPECT_NE(problem.find("no data"), std::string::npos) << problem;

  EXPECT_EQ(transportTopic("camera/left/image_raw", "raw"), "camera/left/image_raw");
  EXPECT_EQ(transportTopic("camera/left/image_raw", "compressed"), "camera/left/image_raw/compressed");
}

TEST(CameraStream, RowsInTimeOrderAndARestartAfterTimeWentBack)
{
  locale_mapping::CameraStream stream(false, locale_vision::LmvOptions());
  sensor_msgs::CameraInfo info;
  info.width = 64;
  info.height = 8;
  info.K[0] = 40.0;
  ASSERT_EQ(stream.setInfo(info), "");
  tf2::BufferCore tf;
  geometry_msgs::TransformStamped mount;
  mount.header.frame_id = "base_link";
  mount.child_frame_id = "camera_left_optical";
  mount.transform.rotation.w = 1.0;
  tf.setTransform(mount, "test", true);
  ASSERT_EQ(stream.lookUpAxis(tf, "base_link", "camera_left_optical"), "");
  sensor_msgs::Image image;
  image.header.frame_id = "camera_left_optical";
  image.width = 64;
  image.height = 8;
  image.step = 64;
  image.encoding = "mono8";
  image.data.assign(64 * 8, 100);
  const locale_mapping::OdometryMotion motion{ 0.3, 0.0 };
  std::string problem;
  image.header.stamp = ros::Time(10.0);
  stream.addImage(image, motion, &problem);
  EXPECT_EQ(problem, "");
  image.header.stamp = ros::Time(10.1);
  stream.addImage(image, motion, &problem);
  EXPECT_EQ(problem, "");
  stream.addImage(image, motion, &problem);  // the same frame twice
  EXPECT_NE(problem.find("is not after the last"), std::string::npos) << problem;
  image.header.stamp = ros::Time(10.05);  // out of order
  stream.addImage(image, motion, &problem);
  EXPECT_NE(problem.find("time order"), std::string::npos) << problem;
  // Time went back (a bag looping): begun afresh, the earlier stamps are new again.
  stream.restart();
  EXPECT_TRUE(stream.rows().empty());
  image.header.stamp = ros::Time(5.0);
  stream.addImage(image, motion, &problem);
  EXPECT_EQ(problem, "");
}
