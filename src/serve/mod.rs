//! `sadr serve`: the thesis's interactive system (its chapter 4) as a local
//! web explorer. The server binds 127.0.0.1 only, serves one page (HTML,
//! JavaScript and CSS embedded in the binary: it works offline) and a JSON
//! API (`api`) on which every geometric decision is the kernel's. It keeps
//! no state: each request carries the page's scene (`scene`) and the answer
//! is computed from it. It reads no file but the one the user named on the
//! command line and writes none: opening and saving happen in the browser.
//!
//! Requests are answered by a few worker threads, so that one long
//! refinement does not freeze the page; each is bounded (body size, point
//! count, refinement budget) and answered with a JSON error when a bound is
//! hit; a handler that panics answers 500 and the server goes on.

pub mod api;
pub mod layers;
pub mod node;
pub mod player;
pub mod scene;

use serde_json::{json, Value};
use std::io::Read;
use std::net::{Ipv4Addr, SocketAddr};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};
use tiny_http::{Header, Method, Request, Response, Server};

/// The largest request body (a 200 000-point scene as JSON strings).
pub const MAX_BODY: usize = 32 << 20;
/// Worker threads answering requests.
pub const WORKERS: usize = 4;
/// The default time limit of one API call, in seconds (`sadr serve
/// --max-seconds`): past it the call is answered 503 with a JSON error.
pub const MAX_SECONDS: f64 = 60.0;
/// Calls past their time limit that may still be computing (a computation
/// cannot be interrupted: it ends in the background, its answer dropped);
/// while this many run, new calls are answered 503 at once.
pub const MAX_OVERDUE: usize = 2;

/// Calls past their time limit still computing.
static OVERDUE: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

const PAGE: &str = include_str!("assets/index.html");
const SCRIPT: &str = include_str!("assets/app.js");
const STYLE: &str = include_str!("assets/app.css");

/// A request that cannot be answered: the HTTP status and a one-line message.
#[derive(Debug, Clone, PartialEq)]
pub struct ApiError {
    pub status: u16,
    pub message: String,
}

impl ApiError {
    pub fn bad(message: impl std::fmt::Display) -> ApiError {
        ApiError {
            status: 400,
            message: message.to_string(),
        }
    }
    pub fn not_found(message: impl Into<String>) -> ApiError {
        ApiError {
            status: 404,
            message: message.into(),
        }
    }
    pub fn too_large(message: impl Into<String>) -> ApiError {
        ApiError {
            status: 413,
            message: message.into(),
        }
    }
    /// Well-formed, but the kernel cannot do it (an impossible refinement).
    pub fn refused(message: impl Into<String>) -> ApiError {
        ApiError {
            status: 422,
            message: message.into(),
        }
    }
}

/// A running server: its address, and how to stop it.
pub struct Running {
    pub addr: SocketAddr,
    stop: Arc<AtomicBool>,
    workers: Vec<JoinHandle<()>>,
}

impl Running {
    pub fn url(&self) -> String {
        format!("http://{}/", self.addr)
    }

    /// A handle that stops the server from another thread (Ctrl-C).
    pub fn stopper(&self) -> Arc<AtomicBool> {
        self.stop.clone()
    }

    /// Waits until the stopper is set and the workers have finished the
    /// requests they hold.
    pub fn wait(self) {
        for w in self.workers {
            let _ = w.join();
        }
    }

    pub fn stop(self) {
        self.stop.store(true, Ordering::SeqCst);
        self.wait();
    }
}

/// The loopback listener with Nagle's algorithm off (TCP_NODELAY, which
/// the sockets it accepts inherit on Linux): with it on, an answer written
/// in two pieces (tiny_http's headers, then the body) waited for the
/// browser's delayed acknowledgement, 40 ms, on many drag moves.
fn listener(port: u16) -> std::io::Result<std::net::TcpListener> {
    use socket2::{Domain, Protocol, Socket, Type};
    let s = Socket::new(Domain::IPV4, Type::STREAM, Some(Protocol::TCP))?;
    s.set_reuse_address(true)?;
    s.set_tcp_nodelay(true)?;
    s.bind(&std::net::SocketAddr::from((Ipv4Addr::LOCALHOST, port)).into())?;
    s.listen(128)?;
    Ok(s.into())
}

/// Why the server could not start: the port and the system's reason.
#[derive(Debug)]
pub struct ListenError {
    pub port: u16,
    pub cause: std::io::Error,
}

impl std::fmt::Display for ListenError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "cannot listen on 127.0.0.1:{}: {}",
            self.port, self.cause
        )
    }
}

impl std::error::Error for ListenError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.cause)
    }
}

/// Starts the server on 127.0.0.1:`port` (0 picks a free port). `initial`
/// is what `GET /api/initial` answers: the named input's scene, or none.
pub fn start(port: u16, initial: Value) -> Result<Running, ListenError> {
    start_with(port, initial, Duration::from_secs_f64(MAX_SECONDS))
}

/// [`start`] with a time limit per API call other than `MAX_SECONDS`.
pub fn start_with(port: u16, initial: Value, limit: Duration) -> Result<Running, ListenError> {
    let failed = |cause| ListenError { port, cause };
    let server = listener(port)
        .and_then(|l| Server::from_listener(l, None).map_err(std::io::Error::other))
        .map_err(failed)?;
    let addr = server
        .server_addr()
        .to_ip()
        .ok_or_else(|| failed(std::io::Error::other("the server has no IP address")))?;
    let server = Arc::new(server);
    let stop = Arc::new(AtomicBool::new(false));
    let initial = Arc::new(initial);
    let workers = (0..WORKERS)
        .map(|_| {
            let (server, stop, initial) = (server.clone(), stop.clone(), initial.clone());
            std::thread::spawn(move || {
                while !stop.load(Ordering::SeqCst) {
                    match server.recv_timeout(Duration::from_millis(100)) {
                        Ok(Some(rq)) => answer(rq, addr, &initial, limit),
                        Ok(None) => {}
                        Err(_) => std::thread::sleep(Duration::from_millis(10)),
                    }
                }
            })
        })
        .collect();
    Ok(Running {
        addr,
        stop,
        workers,
    })
}

fn header(name: &str, value: &str) -> Header {
    Header::from_bytes(name.as_bytes(), value.as_bytes()).expect("a valid header")
}

/// Reads the body, at most `MAX_BODY` bytes.
fn body_of(rq: &mut Request) -> Result<String, ApiError> {
    if rq.body_length().is_some_and(|n| n > MAX_BODY) {
        return Err(ApiError::too_large(format!(
            "the request body is larger than {} MiB",
            MAX_BODY >> 20
        )));
    }
    let mut bytes = Vec::new();
    rq.as_reader()
        .take(MAX_BODY as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| ApiError::bad(format!("cannot read the request body: {e}")))?;
    if bytes.len() > MAX_BODY {
        return Err(ApiError::too_large(format!(
            "the request body is larger than {} MiB",
            MAX_BODY >> 20
        )));
    }
    String::from_utf8(bytes).map_err(|_| ApiError::bad("the request body is not UTF-8"))
}

/// Only requests addressed to this server by its loopback name are
/// answered (a page elsewhere that points a DNS name at 127.0.0.1 cannot
/// drive it).
fn host_ok(rq: &Request, addr: SocketAddr) -> bool {
    let port = addr.port();
    rq.headers()
        .iter()
        .find(|h| h.field.equiv("Host"))
        .map(|h| {
            let v = h.value.as_str();
            v == format!("127.0.0.1:{port}") || v == format!("localhost:{port}")
        })
        .unwrap_or(false)
}

/// Runs one API call with panics caught: the answer's JSON and status.
pub fn call(name: &str, body: &str) -> (u16, Value) {
    let result = std::panic::catch_unwind(|| {
        let v: Value = serde_json::from_str(body)
            .map_err(|e| ApiError::bad(format!("the request body is not JSON: {e}")))?;
        api::handle(name, &v)
    });
    match result {
        Ok(Ok(v)) => (200, v),
        Ok(Err(e)) => (e.status, json!({"error": e.message})),
        Err(_) => (
            500,
            json!({"error": format!("internal error in {name} (please report this); the server goes on")}),
        ),
    }
}

/// [`call`] on its own thread, answered within `limit`: past it, a 503
/// JSON error while the computation ends in the background (its answer
/// dropped); while `MAX_OVERDUE` such computations run, 503 at once.
pub fn call_within(name: &str, body: String, limit: Duration) -> (u16, Value) {
    let overdue = OVERDUE.load(Ordering::SeqCst);
    if overdue >= MAX_OVERDUE {
        return (
            503,
            json!({"error": format!("busy: {overdue} requests past the time limit are still computing; try again when they end")}),
        );
    }
    // 0 computing, 1 abandoned (past the limit), 2 done.
    let (tx, rx) = std::sync::mpsc::channel();
    let state = Arc::new(std::sync::atomic::AtomicU8::new(0));
    let (n, theirs) = (name.to_string(), state.clone());
    std::thread::spawn(move || {
        let answer = call(&n, &body);
        if theirs.swap(2, Ordering::SeqCst) == 1 {
            OVERDUE.fetch_sub(1, Ordering::SeqCst);
        }
        let _ = tx.send(answer);
    });
    if let Ok(answer) = rx.recv_timeout(limit) {
        return answer;
    }
    // Counted before it is marked, so the computation's end (which
    // uncounts it only once marked) never finds it uncounted.
    OVERDUE.fetch_add(1, Ordering::SeqCst);
    if state
        .compare_exchange(0, 1, Ordering::SeqCst, Ordering::SeqCst)
        .is_err()
    {
        // It ended between the timeout and the mark: its answer is sent.
        OVERDUE.fetch_sub(1, Ordering::SeqCst);
        return rx.recv().unwrap_or_else(|_| {
            (
                500,
                json!({"error": format!("internal error in {name}: no answer")}),
            )
        });
    }
    (
        503,
        json!({"error": format!("{name} took more than {} s, the explorer's limit per request (`sadr serve --max-seconds`); use the command line for larger runs", limit.as_secs_f64())}),
    )
}

fn answer(mut rq: Request, addr: SocketAddr, initial: &Value, limit: Duration) {
    let started = Instant::now();
    let url = rq.url().split('?').next().unwrap_or("").to_string();
    let respond = |rq: Request, status: u16, ty: &str, body: String, started: Instant| {
        let ms = started.elapsed().as_secs_f64() * 1e3;
        // One Content-Length body, not chunks: small chunk writes meet the
        // client's delayed acknowledgements (40 ms stalls on loopback).
        let r = Response::from_string(body)
            .with_chunked_threshold(usize::MAX)
            .with_status_code(status)
            .with_header(header("Content-Type", ty))
            .with_header(header("Cache-Control", "no-store"))
            .with_header(header("Server-Timing", &format!("kernel;dur={ms:.3}")));
        let _ = rq.respond(r);
    };
    if !host_ok(&rq, addr) {
        let body = json!({"error": "requests must be addressed to 127.0.0.1 or localhost"});
        return respond(rq, 403, "application/json", body.to_string(), started);
    }
    let json_ty = "application/json; charset=utf-8";
    match (rq.method().clone(), url.as_str()) {
        (Method::Get, "/") | (Method::Get, "/index.html") => respond(
            rq,
            200,
            "text/html; charset=utf-8",
            PAGE.to_string(),
            started,
        ),
        (Method::Get, "/app.js") => respond(
            rq,
            200,
            "text/javascript; charset=utf-8",
            SCRIPT.to_string(),
            started,
        ),
        (Method::Get, "/app.css") => respond(
            rq,
            200,
            "text/css; charset=utf-8",
            STYLE.to_string(),
            started,
        ),
        (Method::Get, "/api/initial") => respond(rq, 200, json_ty, initial.to_string(), started),
        (Method::Post, path) if path.starts_with("/api/") => {
            let name = path.trim_start_matches("/api/").to_string();
            let (status, v) = match body_of(&mut rq) {
                Ok(body) => call_within(&name, body, limit),
                Err(e) => (e.status, json!({"error": e.message})),
            };
            respond(rq, status, json_ty, v.to_string(), started)
        }
        (_, path) => {
            let body = json!({"error": format!("no such page or API call: {path}")});
            respond(rq, 404, json_ty, body.to_string(), started)
        }
    }
}
