// Comparing the teacher's and the student's selections of one frame.
#include "hv/core/TeacherStudentComparison.h"

#include <algorithm>
#include <numeric>

namespace hv {

std::optional<TeacherStudentComparison> TeacherStudentComparison::of(const FrameAnalysis& analysis,
                                                                     const SelectionOptions& options) {
  if (analysis.studentLogits.empty()) return std::nullopt;
  SelectionOptions teacher = options, student = options;
  teacher.selector = Selector::Teacher;
  student.selector = Selector::Student;
  TeacherStudentComparison c;
  c.teacher = select(analysis, teacher);
  c.student = select(analysis, student);
  for (int v : c.teacher.views) c.sharedViews += std::count(c.student.views.begin(), c.student.views.end(), v) > 0;
  c.rankCorrelation = spearman(analysis.teacherLogits, analysis.studentLogits);
  return c;
}

double TeacherStudentComparison::spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = std::min(a.size(), b.size());
  if (n < 2) return 0;
  auto ranks = [n](const std::vector<double>& v) {
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
    std::vector<double> r(n);
    for (size_t k = 0; k < n; ++k) r[order[k]] = static_cast<double>(k);
    return r;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  double d2 = 0;
  for (size_t i = 0; i < n; ++i) d2 += (ra[i] - rb[i]) * (ra[i] - rb[i]);
  const double nn = static_cast<double>(n);
  return 1 - 6 * d2 / (nn * (nn * nn - 1));
}

}  // namespace hv
