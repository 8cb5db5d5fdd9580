// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lcefsi::test
{

/// @brief Numeric columns of a CSV reference table; lines starting with '#'
/// are its source notes and are skipped.
inline std::map<std::string, std::vector<double>>
read_csv(const std::string& file)
{
  std::ifstream in(file);
  if (!in)
    throw std::runtime_error("cannot open reference table " + file);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ','))
      cells.push_back(cell);
    if (names.empty())
    {
      names = cells;
      continue;
    }
    for (std::size_t i = 0; i < cells.size() && i < names.size(); ++i)
      cols[names[i]].push_back(std::stod(cells[i]));
  }
  return cols;
}

} // namespace lcefsi::test
