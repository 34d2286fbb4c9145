// A stored file read in a child process, its result sent back as bytes (io/h5/isolation.hpp): the
// HDF5 library never runs on the file in this process, so damage a read left unseen in the child
// (fuzzing found such files) dies with the child. What the child read is decoded here with its
// serialize() (io/store/stored_serialization.hpp).
#pragma once

#include <exception>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>

#include "io/h5/isolation.hpp"
#include "io/h5/store_error.hpp"
#include "io/store/stored_serialization.hpp"

namespace benthic {

// What `read` returns when run on `path` in a child: the same value, or the same StoreError
// (io/h5/isolation.hpp says what else the child's end may throw).
template <class T>
T read_isolated(const std::filesystem::path& path, const std::function<T()>& read) {
  // Both ends are this build: the archive's own header, which names the Boost version, is left
  // out.
  constexpr unsigned kFlags = boost::archive::no_header;
  const std::string bytes = h5::read_in_child(path, [&] {
    std::ostringstream out(std::ios::binary);
    {
      boost::archive::binary_oarchive ar(out, kFlags);
      T value = read();
      ar << value;
    }
    return std::move(out).str();
  });
  try {
    std::istringstream in(bytes, std::ios::binary);
    boost::archive::binary_iarchive ar(in, kFlags);
    T value;
    ar >> value;
    return value;
  } catch (const std::exception& e) {
    throw StoreError(path, "",
                     std::string("what the reading child sent back cannot be decoded (") +
                         e.what() + "): a bug of benthic; please report it with the file");
  }
}

}  // namespace benthic
