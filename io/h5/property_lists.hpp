// The property lists of every file and object the store creates: the choices that make the files
// robust, reproducible and readable by any HDF5 >= 1.8 (h5py, ParaView).
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <vector>

#include "io/h5/handle.hpp"

namespace benthic::h5 {

// File access:
//  - the 1.8 file format (superblock v2, object headers v2): its metadata carries checksums, so a
//    damaged file is detected rather than misread, and every HDF5 since 1.8 reads it;
//  - no file locking: a reader (h5py, ParaView, `benthic info`) may hold a file open while the
//    job appends to it, and the job never fails for it (the store's own directory lock keeps two
//    jobs apart);
//  - closing a file with objects still open is an error, which catches leaks in the store.
Handle file_access_list();

// Object creation (groups, datasets): no access or modification times in object headers, so that
// a job run twice writes the same bytes.
Handle group_creation_list();

// An extendible dataset of `rank` dimensions chunked by `chunk`: deflate level 4 and, for
// numbers, byte shuffle and a Fletcher-32 checksum per chunk, so that a damaged chunk is reported
// when read (HDF5 accepts neither for variable-length strings, whose text lives in the file's
// global heap anyway). No access or modification times.
Handle column_creation_list(const std::vector<hsize_t>& chunk, bool numbers);

// A fixed-size dataset (stored contiguous), no times.
Handle array_creation_list();

// Rows per chunk of a column whose rows take `row_bytes`: about 64 KiB per chunk.
hsize_t chunk_rows(std::size_t row_bytes);

}  // namespace benthic::h5
