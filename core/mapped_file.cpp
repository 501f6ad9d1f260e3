#include "core/mapped_file.h"

#include "core/error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace cornrow::core {

std::shared_ptr<const MappedFile> MappedFile::open(const std::filesystem::path& path, std::size_t offset, std::size_t length)
{
    const std::string name = path.string();
    const int fd = ::open(name.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw InputError(name + ": cannot open (" + std::strerror(errno) + ")");
    struct stat st {};
    if (fstat(fd, &st) != 0 || static_cast<std::size_t>(st.st_size) < offset || static_cast<std::size_t>(st.st_size) - offset < length) {
        ::close(fd);
        throw InputError(name + ": shorter than the " + std::to_string(length) + " bytes of voxels its header claims");
    }
    const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t start = offset / page * page;  // mmap's offset must be page aligned
    std::shared_ptr<MappedFile> file(new MappedFile);
    file->mapped_ = offset - start + length;
    file->offset_ = offset - start;
    file->length_ = length;
    if (file->mapped_ > 0) {
        void* base = mmap(nullptr, file->mapped_, PROT_READ, MAP_PRIVATE, fd, static_cast<off_t>(start));
        const int error = errno;
        ::close(fd);
        if (base == MAP_FAILED)
            throw InputError(name + ": cannot map (" + std::strerror(error) + ")");
        file->base_ = static_cast<std::byte*>(base);
    } else {
        ::close(fd);
    }
    return file;
}

MappedFile::~MappedFile()
{
    if (base_)
        munmap(base_, mapped_);
}

void MappedFile::release(std::size_t first, std::size_t count) const
{
    if (!base_ || count == 0)
        return;
    const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t begin = (offset_ + first + page - 1) / page * page;
    const std::size_t end = std::min(offset_ + first + count, mapped_) / page * page;
    if (end > begin)
        madvise(base_ + begin, end - begin, MADV_DONTNEED);
}

}  // namespace cornrow::core
