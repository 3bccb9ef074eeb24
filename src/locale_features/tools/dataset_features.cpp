// dataset_features: a dataset directory (build_dataset's index.csv and maps) to one CSV row of labels
// and named features per map set.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "locale_core/atomic_file.h"
#include "locale_core/csv_line.h"
#include "locale_core/locale_map_io.h"
#include "locale_features/features.h"

int main(int argc, char** argv)
{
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
      std::fprintf(stderr, "usage: dataset_features --dataset DIR --out FEATURES.csv [--log-scale] [--drop-phi7-sign] "
                           "[--sensors sonar,vision,infrared] [--extras]\n");
      return 2;
    }
  }
  if (dataset.empty() || out.empty())
  {
    std::fprintf(stderr, "dataset_features: --dataset and --out are required\n");
    return 2;
  }
  const std::string index_path = dataset + "/index.csv";
  std::ifstream index(index_path);
  std::string header_line;
  if (!index || !std::getline(index, header_line))
  {
    std::fprintf(stderr, "dataset_features: %s: missing or empty\n", index_path.c_str());
    return 1;
  }
  const auto header = locale_core::splitCsvLine(header_line);
  auto column = [&](const std::string& name) {
    for (size_t k = 0; k < header.size(); ++k)
      if (header[k] == name)
        return static_cast<int>(k);
    return -1;
  };
  const int c_id = column("locale_id"), c_name = column("locale_name"), c_type = column("locale_type"),
            c_run = column("run"), c_map = column("map_name");
  if (c_id < 0 || c_name < 0 || c_type < 0 || c_run < 0 || c_map < 0)
  {
    std::fprintf(stderr, "dataset_features: %s lacks a column of locale_id, locale_name, locale_type, run, map_name\n",
                 index_path.c_str());
    return 1;
  }
  std::ostringstream csv;
  csv << "locale_id,locale_name,locale_type,run";
  for (const std::string& n : locale_features::featureNames(options))
    csv << "," << n;
  csv << ",empty_sensors\n";
  int rows = 0;
  try
  {
    for (std::string line; std::getline(index, line);)
    {
      if (line.empty())
        continue;
      const auto f = locale_core::splitCsvLine(line);
      const std::string map = f.at(c_map);  // <locale id>/<map name>
      const auto maps = locale_core::loadLocaleMapSet(dataset + "/" + map);
      const auto features = locale_features::computeFeatures(maps, options);
      csv << f[c_id] << ",\"" << f[c_name] << "\"," << f[c_type] << "," << f[c_run];
      char number[32];
      for (double v : features.values)
      {
        std::snprintf(number, sizeof(number), "%.17g", v);
        csv << "," << number;
      }
      csv << ",";
      for (size_t k = 0; k < features.empty_sensors.size(); ++k)
        csv << (k ? ";" : "") << features.empty_sensors[k];
      csv << "\n";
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
