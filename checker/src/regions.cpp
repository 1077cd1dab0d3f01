#include "report.hpp"
namespace fogcheck {
void check_regions_csv(const std::string&, const std::string&, Report& r) { r.fail("regions", "", "todo"); }
void check_regions_json(const json&, Report& r) { r.fail("regions", "", "todo"); }
}
