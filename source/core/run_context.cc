#include <topofem/core/run_context.h>

#include <stdexcept>

namespace topofem
{
  namespace
  {
    // Writes to two buffers at once (terminal and log file); null ones are skipped.
    class TeeBuffer : public std::streambuf
    {
    public:
      TeeBuffer(std::streambuf *a, std::streambuf *b)
        : a(a)
        , b(b)
      {}

    protected:
      int
      overflow(int c) override
      {
        if (c == EOF)
          return !EOF;
        if (a && a->sputc(c) == EOF)
          return EOF;
        if (b && b->sputc(c) == EOF)
          return EOF;
        return c;
      }

      int
      sync() override
      {
        return ((a ? a->pubsync() : 0) == 0 && (b ? b->pubsync() : 0) == 0) ? 0 : -1;
      }

    private:
      std::streambuf *a, *b;
    };
  } // namespace

  RunContext::RunContext(MPI_Comm communicator, const std::filesystem::path &output_directory)
    : mpi_communicator(communicator)
    , directory(output_directory)
    , stats(output_directory / "statistics",
            dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
  {
    if (is_root())
      {
        log_file.open(directory / "log.txt");
        if (!log_file)
          throw std::runtime_error("cannot write '" + (directory / "log.txt").string() + "'");
        tee_buffer = std::make_unique<TeeBuffer>(std::cout.rdbuf(), log_file.rdbuf());
      }
    else
      tee_buffer = std::make_unique<TeeBuffer>(nullptr, nullptr);
    log_stream = std::make_unique<std::ostream>(tee_buffer.get());
  }

  RunContext::~RunContext()
  {
    log_stream->flush();
  }

  std::filesystem::path
  RunContext::output_path(const std::string &relative) const
  {
    const std::filesystem::path path = directory / relative;
    if (is_root())
      std::filesystem::create_directories(path.parent_path());
    return path;
  }
} // namespace topofem
