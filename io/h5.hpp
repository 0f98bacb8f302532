#pragma once
// RAII handles and small helpers over the HDF5 C API.
#include <hdf5.h>

#include <string>
#include <vector>

namespace hopf::h5 {

class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Writes a double dataset of the given dimensions (row-major) under loc.
void write(hid_t loc, const std::string& name, const std::vector<double>& data, const std::vector<hsize_t>& dims);
void write_attr(hid_t loc, const std::string& name, double v);
void write_attr(hid_t loc, const std::string& name, const std::string& v);
// Reads a whole double dataset; throws hopf::Error naming the file and dataset when absent or malformed.
std::vector<double> read(hid_t loc, const std::string& name, const std::string& file);
double read_attr(hid_t loc, const std::string& name, const std::string& file);
std::string read_attr_string(hid_t loc, const std::string& name, const std::string& file);

}  // namespace hopf::h5
