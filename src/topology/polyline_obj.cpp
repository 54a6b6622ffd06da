// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "topology/polyline_obj.h"

#include <fstream>
#include <iomanip>

namespace ReSy {
namespace internal {

Error_code write_polylines_obj(const std::string& path, const std::string& header, std::size_t count,
                               const std::function<const std::vector<Point_3d>&(std::size_t)>& points,
                               const std::function<void(std::size_t, std::ostream&)>& describe, bool segments)
{
  std::ofstream out(path);
  if(!out)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  out << "# " << header << '\n' << std::setprecision(10);
  for(std::size_t i = 0; i < count; ++i)
    for(const Point_3d& p : points(i))
      out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  std::size_t base = 1;
  for(std::size_t i = 0; i < count; ++i) {
    describe(i, out);
    const std::size_t n = points(i).size();
    if(n >= 2 && segments)
      for(std::size_t k = 0; k + 1 < n; ++k)
        out << "l " << base + k << ' ' << base + k + 1 << '\n';
    else if(n >= 2) {
      out << 'l';
      for(std::size_t k = 0; k < n; ++k)
        out << ' ' << base + k;
      out << '\n';
    }
    base += n;
  }
  out.close();
  return out ? Error_code::OK : Error_code::ERROR_CANNOT_WRITE_FILE;
}

} // namespace internal
} // namespace ReSy
