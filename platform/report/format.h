// The summary's layout: a label column, then the figures.
#pragma once

#include <iomanip>
#include <ostream>

namespace bvh::report {

inline std::ostream& row(std::ostream& out, const char* label) {
    return out << "  " << std::left << std::setw(20) << label << std::right;
}

}  // namespace bvh::report
