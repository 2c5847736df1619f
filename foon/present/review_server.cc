#include "foon/present/review_server.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <memory>
#include <ostream>
#include <set>

#include "foon/present/graphviz.h"
#include "foon/present/review_site.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

/// How long a connection may take to send a request, or to take an answer, before it is
/// closed: a player keeps its connection open between the parts it asks for.
constexpr auto request_time = std::chrono::seconds(60);

std::string_view view(beast::string_view text) {
  return {text.data(), text.size()};
}

/// The Host headers answered: those that name this server by a loopback address. A page of
/// another site that a browser was made to send here (DNS rebinding) names its own host
/// and gets 403. Bound to an address other than loopback, every host is answered.
class Hosts {
 public:
  Hosts(const asio::ip::address& address, std::uint16_t port) : any_(!address.is_loopback()) {
    const std::string p = ":" + std::to_string(port);
    for (const std::string host : {"127.0.0.1", "localhost", "[::1]"}) allowed_.insert(host + p);
    allowed_.insert((address.is_v6() ? "[" + address.to_string() + "]" : address.to_string()) + p);
  }
  bool allows(std::string_view host) const { return any_ || allowed_.count(std::string(host)) > 0; }

 private:
  bool any_;
  std::set<std::string> allowed_;
};

/// The file opened for reading when it is a regular one, else -1: a FIFO put in a video's
/// place would block the server's one thread in open(), and every page with it.
int open_regular_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return -1;
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    return -1;
  }
  return fd;
}

/// part.size() bytes of the file from offset into part; false when it has fewer.
bool read_exactly(int fd, std::string& part, std::uint64_t offset) {
  for (std::size_t done = 0; done < part.size();) {
    const ssize_t got = ::pread(fd, part.data() + done, part.size() - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    done += static_cast<std::size_t>(got);
  }
  return true;
}

/// The answer to a request that could not be read, when there is one to give.
struct Refusal {
  http::status status;
  std::string text;
};

std::optional<Refusal> refusal_of(const beast::error_code& error) {
  if (error == http::error::header_limit || error == http::error::buffer_overflow) {
    return Refusal{http::status::request_header_fields_too_large,
                   "431: the request's line and headers are larger than this server reads (8 KiB)\n"};
  }
  if (error == http::error::body_limit) {
    return Refusal{http::status::payload_too_large,
                   "413: the request's body is larger than this server reads (GET and HEAD need none)\n"};
  }
  // Any other of the parser's: a request that is no HTTP/1 request. (end_of_stream and
  // partial_message are the client's going away.)
  if (error.category() == beast::error_code(http::error::bad_target).category() &&
      error != http::error::end_of_stream && error != http::error::partial_message) {
    return Refusal{http::status::bad_request, "400: not an HTTP request this server can read\n"};
  }
  return std::nullopt;
}

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, ReviewSite& site, const Hosts& hosts)
      : stream_(std::move(socket)), site_(site), hosts_(hosts) {}

  void read() {
    request_ = {};
    stream_.expires_after(request_time);
    http::async_read(stream_, buffer_, request_, [self = shared_from_this()](beast::error_code error, std::size_t) {
      if (!error) return self->answer();
      if (const auto refusal = refusal_of(error)) return self->refuse(*refusal);
      self->close();  // closed, timed out, or cut short: no one to answer
    });
  }

 private:
  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  /// A request that could not be read: answered, then the connection closed (what
  /// follows in it cannot be told from the rest of this one).
  void refuse(const Refusal& refusal) {
    auto response = std::make_shared<http::response<http::string_body>>(refusal.status, 11);
    response->set(http::field::content_type, "text/plain; charset=utf-8");
    response->set("X-Content-Type-Options", "nosniff");
    response->keep_alive(false);
    response->body() = refusal.text;
    response->prepare_payload();
    send(std::move(response));
  }

  template <class Body>
  void send(std::shared_ptr<http::response<Body>> response) {
    stream_.expires_after(request_time);
    http::async_write(stream_, *response, [self = shared_from_this(), response](beast::error_code error, std::size_t) {
      if (error || response->need_eof()) return self->close();
      self->read();
    });
  }

  /// What every answer says of itself: a text is never sniffed for another type (and a
  /// page, which changes as its file is saved, never cached); a file is read in parts.
  template <class Body>
  void describe(http::response<Body>& response, const std::string& type, bool file, bool no_store) {
    response.set(http::field::content_type, type);
    if (file) {
      response.set(http::field::accept_ranges, "bytes");
    } else {
      response.set("X-Content-Type-Options", "nosniff");
    }
    if (no_store) response.set(http::field::cache_control, "no-store");
    response.keep_alive(request_.keep_alive());
  }

  /// A HEAD request gets the headers a GET would, and no body.
  void send_head(http::status status, const std::string& type, std::uint64_t length, const std::string& range,
                 bool file, bool no_store) {
    auto response = std::make_shared<http::response<http::empty_body>>(status, request_.version());
    describe(*response, type, file, no_store);
    if (!range.empty()) response->set(http::field::content_range, range);
    response->content_length(length);
    send(std::move(response));
  }

  void send_text(http::status status, const std::string& type, std::string body, bool no_store) {
    if (request_.method() == http::verb::head) return send_head(status, type, body.size(), "", false, no_store);
    auto response = std::make_shared<http::response<http::string_body>>(status, request_.version());
    describe(*response, type, false, no_store);
    response->body() = std::move(body);
    response->prepare_payload();
    send(std::move(response));
  }

  void answer() {
    if (request_.method() != http::verb::get && request_.method() != http::verb::head) {
      return send_text(http::status::method_not_allowed, "text/plain; charset=utf-8", "405: only GET and HEAD\n", true);
    }
    if (!hosts_.allows(view(request_[http::field::host]))) {
      return send_text(http::status::forbidden, "text/plain; charset=utf-8",
                       "403: this server answers requests for its loopback address only\n", true);
    }
    const SiteResponse site = site_.respond(view(request_.target()), view(request_[http::field::range]));
    if (site.status == 416) {
      auto response =
          std::make_shared<http::response<http::empty_body>>(http::status::range_not_satisfiable, request_.version());
      response->set(http::field::content_range, "bytes */" + std::to_string(site.file_size));
      response->keep_alive(request_.keep_alive());
      response->content_length(0);
      return send(std::move(response));
    }
    if (site.file.empty()) {
      return send_text(static_cast<http::status>(site.status), site.content_type, site.body, site.no_store);
    }
    send_file(site);
  }

  void send_file(const SiteResponse& site) {
    const std::string range = site.status == 206 ? "bytes " + std::to_string(site.offset) + "-" +
                                                       std::to_string(site.offset + site.length - 1) + "/" +
                                                       std::to_string(site.file_size)
                                                 : "";
    if (request_.method() == http::verb::head) {
      return send_head(static_cast<http::status>(site.status), site.content_type, site.length, range, true,
                       site.no_store);
    }
    const int fd = open_regular_file(site.file);
    if (fd < 0) return send_text(http::status::not_found, "text/plain; charset=utf-8", "404: not readable\n", true);
    if (site.status == 200) {
      // The whole file, streamed from it.
      beast::file file;
      file.native_handle(fd);
      http::file_body::value_type body;
      beast::error_code error;
      body.reset(std::move(file), error);
      if (error) return send_text(http::status::not_found, "text/plain; charset=utf-8", "404: not readable\n", true);
      auto response =
          std::make_shared<http::response<http::file_body>>(std::piecewise_construct, std::make_tuple(std::move(body)),
                                                            std::make_tuple(http::status::ok, request_.version()));
      describe(*response, site.content_type, true, site.no_store);
      response->prepare_payload();
      return send(std::move(response));
    }
    std::string part(site.length, '\0');
    const bool read = read_exactly(fd, part, site.offset);
    ::close(fd);
    if (!read) return send_text(http::status::not_found, "text/plain; charset=utf-8", "404: not readable\n", true);
    auto response =
        std::make_shared<http::response<http::string_body>>(http::status::partial_content, request_.version());
    describe(*response, site.content_type, true, site.no_store);
    response->set(http::field::content_range, range);
    response->body() = std::move(part);
    response->prepare_payload();
    send(std::move(response));
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  ReviewSite& site_;
  const Hosts& hosts_;
};

/// Set by SIGINT and SIGTERM while serving: a drawing under way reads it, and dot (which a
/// large annotation keeps busy for minutes) is killed at once instead of waited for.
std::atomic<bool> stopping{false};
int stop_pipe[2] = {-1, -1};

extern "C" void on_stop_signal(int) {
  stopping.store(true);
  const char byte = 0;
  const ssize_t wrote = ::write(stop_pipe[1], &byte, 1);  // the loop wakes up, and ends
  static_cast<void>(wrote);
}

/// SIGINT's and SIGTERM's handlers while serving, put back as they were after. (Not
/// Asio's signal_set: its handler is run by the loop, which a drawing under way holds up.)
class StopSignals {
 public:
  StopSignals() {
    if (::pipe2(stop_pipe, O_CLOEXEC | O_NONBLOCK) != 0) throw WriteError("cannot make a pipe to stop the server by");
    stopping.store(false);
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    action.sa_flags = SA_RESTART;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &before_int_);
    ::sigaction(SIGTERM, &action, &before_term_);
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &before_int_, nullptr);
    ::sigaction(SIGTERM, &before_term_, nullptr);
    ::close(stop_pipe[0]);
    ::close(stop_pipe[1]);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  /// A descriptor of its own for the loop to read, which a byte wakes up.
  int wake_up() const { return ::dup(stop_pipe[0]); }

 private:
  struct sigaction before_int_ {
  }, before_term_{};
};

class Listener {
 public:
  Listener(asio::io_context& context, tcp::acceptor& acceptor, ReviewSite& site, const Hosts& hosts)
      : context_(context), acceptor_(acceptor), site_(site), hosts_(hosts) {}

  void accept() {
    acceptor_.async_accept(context_, [this](beast::error_code error, tcp::socket socket) {
      if (error == asio::error::operation_aborted) return;  // stopping
      if (!error) std::make_shared<Session>(std::move(socket), site_, hosts_)->read();
      accept();
    });
  }

 private:
  asio::io_context& context_;
  tcp::acceptor& acceptor_;
  ReviewSite& site_;
  const Hosts& hosts_;
};

}  // namespace

std::optional<std::string> bind_address_problem(const std::string& address) {
  beast::error_code error;
  asio::ip::make_address(address, error);
  if (error) return "'" + address + "' is no IPv4 or IPv6 address to bind to";
  return std::nullopt;
}

int serve_reviews(const ServeOptions& options, std::ostream& out, std::ostream& log) {
  const StopSignals signals;
  const asio::ip::address address = asio::ip::make_address(options.address);
  // Each drawing within the server's time limit, and given up at once when it is stopped:
  // dot runs on the one thread that answers every page.
  const DrawSvg draw = [&](const std::string& dot) {
    return foon::draw(dot, "svg", {.time = options.draw_time, .stop = &stopping});
  };
  // Others reach a server on any other address: it serves them no file of the machine but
  // the videos beside the annotations.
  ReviewSite site(options.files, options.labels, draw, &log,
                  address.is_loopback() ? VideoReach::any_named : VideoReach::inside_folders);
  asio::io_context context(1);
  tcp::acceptor acceptor(context);
  beast::error_code error;
  const tcp::endpoint wanted(address, options.port);
  acceptor.open(wanted.protocol(), error);
  if (!error) acceptor.set_option(asio::socket_base::reuse_address(true), error);
  if (!error) acceptor.bind(wanted, error);
  if (!error) acceptor.listen(asio::socket_base::max_listen_connections, error);
  if (error) {
    throw WriteError("cannot serve on " + options.address + " port " + std::to_string(options.port) + ": " +
                     error.message());
  }
  const std::uint16_t port = acceptor.local_endpoint().port();
  const Hosts hosts(address, port);
  // Ctrl-C and SIGTERM end the loop; the acceptor and every connection close with it.
  asio::posix::stream_descriptor stop(context, signals.wake_up());
  char byte = 0;
  stop.async_read_some(asio::buffer(&byte, 1), [&](beast::error_code, std::size_t) {
    beast::error_code ignored;
    acceptor.close(ignored);
    context.stop();
  });
  Listener listener(context, acceptor, site, hosts);
  listener.accept();
  const std::string host = address.is_v6() ? "[" + address.to_string() + "]" : address.to_string();
  out << "serving http://" << host << ":" << port << "/" << std::endl;
  context.run();
  return exit_code::success;
}

}  // namespace foon::annotate
