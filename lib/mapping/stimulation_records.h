#pragma once
// Stimulation records of a mapping session ([Matthaeus2008] §4.5.1): per pulse the coil pose and the
// responses of every recorded muscle.
// CSV columns: pos_x,pos_y,pos_z (coil centre, mm, mesh coordinates); x_x,x_y,x_z, y_x,y_y,y_z,
// z_x,z_y,z_z (coil axes as unit vectors in mesh coordinates: +z into the head, +y to the handle);
// optional didt (A/s, scales that pulse's field); every other column is one muscle's responses.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/describe.h"

namespace cm::mapping {

struct StimulationRecords {
  std::vector<Eigen::Matrix4d> poses;
  std::vector<double> didt;
  std::vector<std::string> muscles;
  Eigen::MatrixXd responses;
  std::vector<long> lines;
};
CM_DESCRIBE(StimulationRecords, "a mapping session", (poses, "(n, 4, 4) ^M T_C per pulse (coil -> mesh, mm)"),
            (didt, "(n,) A/s per pulse (1e6 when the file has no didt column)"),
            (muscles, "response column names, file order"), (responses, "(n, m), one column per muscle"),
            (lines, "file line of each pulse (0: not from a file)"))

// Reads and checks the file: >= 3 pulses; axes orthonormal and right-handed within `tolerance`
// (the error names the row); responses finite (a NaN or missing value names the row and muscle:
// pulses are never dropped silently); at least one response column. Throws cm::InputError.
StimulationRecords read_stimulation_records(const std::string& path, double tolerance = 1e-3);

// Builds records from arrays (Python): poses n x 4 x 4, responses n x m. Same checks.
StimulationRecords make_stimulation_records(const std::vector<Eigen::Matrix4d>& poses, const Eigen::MatrixXd& responses,
                                            std::vector<std::string> muscles, std::vector<double> didt = {},
                                            double tolerance = 1e-3);

// Writes records in the CSV format above (through a temporary file).
// Checks the records as read_stimulation_records does before writing, so that a written file is
// always one that map reads.
void write_stimulation_records(const std::string& path, const StimulationRecords& records);

// Response (muscle) column names: non-empty, distinct, none of the pose columns or "didt".
// Throws InputError naming `where` (a file or an option) and the name.
void check_muscle_names(const std::vector<std::string>& muscles, const std::string& where);

// The pose columns, in file order.
const std::vector<std::string>& pose_columns();

}  // namespace cm::mapping
