// dataset_features: a dataset directory (build_dataset's index.csv and maps) to one CSV row of labels
// and named features per map set.
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "locale_core/atomic_file.h"
#include "locale_core/command_line.h"
#include "locale_core/csv.h"
#include "locale_core/dataset_index.h"
#include "locale_core/locale_map_io.h"
#include "locale_features/features.h"

namespace
{
const char* kUsage = "usage: dataset_features --dataset DIR --out FEATURES.csv [--log-scale] [--drop-phi7-sign] "
                     "[--sensors sonar,vision,infrared] [--extras]\n";
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  std::string dataset, out;
  locale_features::FeatureOptions options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--dataset" && i + 1 < argc)
      dataset = argv[++i];
    else if (arg == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (arg == "--log-scale")
      options.log_scale = true;
    else if (arg == "--drop-phi7-sign")
      options.keep_phi7_sign = false;
    else if (arg == "--extras")
    {
      options.standard_moments = true;
      options.fourier_descriptors = 8;
    }
    else if (arg == "--sensors" && i + 1 < argc)
    {
      options.sensors.clear();
      std::stringstream list(argv[++i]);
      for (std::string s; std::getline(list, s, ',');)
        if (!s.empty())
          options.sensors.push_back(s);
    }
    else
    {
      std::fputs(kUsage, stderr);
      return 2;
    }
  }
  if (dataset.empty() || out.empty())
  {
    std::fprintf(stderr, "dataset_features: --dataset and --out are required\n");
    return 2;
  }
  std::ostringstream csv;
  int rows = 0;
  try
  {
    const locale_core::DatasetIndex index = locale_core::readDatasetIndex(dataset + "/index.csv");
    for (const std::string& problem : index.problems)
      std::fprintf(stderr, "dataset_features: %s/index.csv %s: skipped\n", dataset.c_str(), problem.c_str());
    std::vector<std::string> header{ "locale_id", "locale_name", "locale_type", "run" };
    for (const std::string& n : locale_features::featureNames(options))
      header.push_back(n);
    header.push_back("empty_sensors");
    csv << locale_core::csvRecord(header) << "\n";
    for (const locale_core::DatasetIndexRow& row : index.rows)
    {
      const auto maps = locale_core::loadLocaleMapSet(dataset + "/" + row.map_name);
      const auto features = locale_features::computeFeatures(maps, options);
      std::vector<std::string> fields{ row.locale_id, row.locale_name, row.locale_type, std::to_string(row.run) };
      char number[32];
      for (double v : features.values)
      {
        std::snprintf(number, sizeof(number), "%.17g", v);
        fields.push_back(number);
      }
      std::string empty;
      for (size_t k = 0; k < features.empty_sensors.size(); ++k)
        empty += (k ? ";" : "") + features.empty_sensors[k];
      fields.push_back(empty);
      csv << locale_core::csvRecord(fields) << "\n";
      ++rows;
    }
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "dataset_features: %s\n", e.what());
    return 1;
  }
  try
  {
    locale_core::writeTextFileAtomically(out, csv.str());
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "dataset_features: %s\n", e.what());
    return 1;
  }
  std::printf("dataset_features: %d map sets, %zu features each, to %s\n", rows,
              locale_features::featureNames(options).size(), out.c_str());
  return 0;
}
