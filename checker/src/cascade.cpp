#include "report.hpp"
namespace fogcheck {
void check_cascade(const json&, Report& r) { r.fail("cascade", "", "todo"); }
}
