#include "io/h5.hpp"

#include "blocks/error.hpp"

namespace hopf::h5 {

void write(hid_t loc, const std::string& name, const std::vector<double>& data, const std::vector<hsize_t>& dims) {
  Handle space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle set(H5Dcreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!set.ok() || H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw InternalError("HDF5: cannot write dataset '" + name + "'");
}

void write_attr(hid_t loc, const std::string& name, double v) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.ok() || H5Awrite(a, H5T_NATIVE_DOUBLE, &v) < 0) throw InternalError("HDF5: cannot write attribute '" + name + "'");
}

void write_attr(hid_t loc, const std::string& name, const std::string& v) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, v.size() + 1);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.ok() || H5Awrite(a, type, v.c_str()) < 0) throw InternalError("HDF5: cannot write attribute '" + name + "'");
}

std::vector<double> read(hid_t loc, const std::string& name, const std::string& file) {
  if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) <= 0) throw InputError("HDF5 file '" + file + "': no dataset '" + name + "'");
  Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(set), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (!set.ok() || n < 0) throw InputError("HDF5 file '" + file + "': cannot open dataset '" + name + "'");
  std::vector<double> v(static_cast<size_t>(n));
  if (H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw InputError("HDF5 file '" + file + "': cannot read dataset '" + name + "' (corrupt?)");
  return v;
}

double read_attr(hid_t loc, const std::string& name, const std::string& file) {
  if (H5Aexists(loc, name.c_str()) <= 0) throw InputError("HDF5 file '" + file + "': no attribute '" + name + "'");
  Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
  double v = 0;
  if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) throw InputError("HDF5 file '" + file + "': cannot read attribute '" + name + "'");
  return v;
}

std::string read_attr_string(hid_t loc, const std::string& name, const std::string& file) {
  if (H5Aexists(loc, name.c_str()) <= 0) throw InputError("HDF5 file '" + file + "': no attribute '" + name + "'");
  Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(a), H5Tclose);
  std::string s(H5Tget_size(type), '\0');
  if (H5Aread(a, type, s.data()) < 0) throw InputError("HDF5 file '" + file + "': cannot read attribute '" + name + "'");
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

}  // namespace hopf::h5
