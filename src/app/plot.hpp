#pragma once
// `sedrans plot DIR`: the profiles and time series of one run folder as
// gnuplot figures in DIR/plots/ (NAME.gp, NAME.png, NAME.svg), in the style
// of the validation report (validation/drivers/driver.cpp add_figure). The
// columns are found by name in each table's "# columns:" line
// (docs/output.md), so the scripts follow the tables.
#include <string>
#include <vector>

namespace sedrans::app {

// args: the words after "plot". Returns the exit status (0 ok, 1 usage,
// 2 not a run folder, 4 gnuplot missing or failed); prints its messages.
int plot_command(const std::vector<std::string>& args);

}  // namespace sedrans::app
