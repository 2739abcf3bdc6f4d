#include "analyses/io/csv.hpp"

#include <cmath>
#include <stdexcept>

#include "cont/core/errors.hpp"
#include "cont/core/interval.hpp"

namespace analyses {

std::string format_number(double v) {
  return cont::shortest_text(v);
}

CsvWriter::CsvWriter(std::filesystem::path file, std::vector<std::string> columns)
    : file_(std::move(file)), out_(file_), columns_(columns.size()) {
  if (!out_) throw cont::InputError(file_.string(), "output", "cannot create the file");
  for (const auto& name : columns) *this << std::string_view(name);
  end_row();
  rows_ = 0;
}

void CsvWriter::cell(std::string_view text) {
  if (cells_in_row_++ > 0) out_ << ',';
  out_ << text;
}

CsvWriter& CsvWriter::operator<<(double value) {
  cell(format_number(value));
  return *this;
}

CsvWriter& CsvWriter::operator<<(int value) {
  cell(std::to_string(value));
  return *this;
}

CsvWriter& CsvWriter::operator<<(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    cell(text);
    return *this;
  }
  std::string quoted = "\"";
  for (char ch : text) {
    if (ch == '"') quoted += '"';
    quoted += ch;
  }
  quoted += '"';
  cell(quoted);
  return *this;
}

void CsvWriter::end_row() {
  if (cells_in_row_ != columns_)
    throw std::logic_error("CsvWriter: row of " + std::to_string(cells_in_row_) + " cells for " +
                           std::to_string(columns_) + " columns in " + file_.string());
  out_ << '\n';
  cells_in_row_ = 0;
  ++rows_;
}

void CsvWriter::close() {
  out_.flush();
  out_.close();
  if (!out_) throw cont::InputError(file_.string(), "output", "write failed");
}

}  // namespace analyses
