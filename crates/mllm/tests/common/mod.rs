//! A scripted HTTP server on 127.0.0.1 for fault tests: each connection gets the next reply of
//! the script (the last one repeats), and the request bodies are kept for inspection.
#![allow(dead_code)]

use std::io::{Read, Write};
use std::net::TcpListener;
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// What the server does with one connection.
#[derive(Clone)]
pub enum Reply {
    /// Status, extra headers, body.
    Http(u16, Vec<(&'static str, String)>, String),
    /// Reads the request, then waits this long before closing without answering.
    Hang(Duration),
    /// Reads the request and closes the connection at once.
    Drop,
}

/// A running scripted server.
pub struct TestServer {
    /// Base URL up to `/v1`.
    pub url: String,
    /// Raw requests received (headers and body).
    pub requests: Arc<Mutex<Vec<String>>>,
}

/// A chat-completion reply whose message content is `content`.
pub fn completion(content: &str) -> Reply {
    let body = serde_json::json!({
        "id": "x", "object": "chat.completion", "model": "test-model",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": 100, "completion_tokens": 20, "total_tokens": 120}
    });
    Reply::Http(200, vec![], body.to_string())
}

/// Starts a server that plays `script` and serves at most `max_connections` connections.
pub fn serve(script: Vec<Reply>, max_connections: usize) -> TestServer {
    let listener = TcpListener::bind("127.0.0.1:0").expect("bind loopback");
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    let requests = Arc::new(Mutex::new(Vec::new()));
    let seen = requests.clone();
    std::thread::spawn(move || {
        for (i, stream) in listener.incoming().take(max_connections).enumerate() {
            let Ok(mut stream) = stream else { continue };
            stream.set_read_timeout(Some(Duration::from_secs(5))).ok();
            let raw = read_request(&mut stream);
            seen.lock().unwrap().push(raw);
            let reply = script
                .get(i)
                .or(script.last())
                .cloned()
                .expect("non-empty script");
            match reply {
                Reply::Http(status, headers, body) => {
                    let mut head = format!(
                        "HTTP/1.1 {status} X\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n",
                        body.len()
                    );
                    for (k, v) in headers {
                        head += &format!("{k}: {v}\r\n");
                    }
                    head += "\r\n";
                    stream.write_all(head.as_bytes()).ok();
                    stream.write_all(body.as_bytes()).ok();
                }
                Reply::Hang(d) => std::thread::sleep(d),
                Reply::Drop => {}
            }
        }
    });
    TestServer { url, requests }
}

fn read_request(stream: &mut std::net::TcpStream) -> String {
    let mut buf = Vec::new();
    let mut chunk = [0u8; 4096];
    loop {
        let n = stream.read(&mut chunk).unwrap_or(0);
        if n == 0 {
            break;
        }
        buf.extend_from_slice(&chunk[..n]);
        if let Some(end) = find(&buf, b"\r\n\r\n") {
            let head = String::from_utf8_lossy(&buf[..end]).to_lowercase();
            let len = head
                .lines()
                .find_map(|l| {
                    l.strip_prefix("content-length:")
                        .map(|v| v.trim().parse::<usize>().unwrap_or(0))
                })
                .unwrap_or(0);
            while buf.len() < end + 4 + len {
                let n = stream.read(&mut chunk).unwrap_or(0);
                if n == 0 {
                    break;
                }
                buf.extend_from_slice(&chunk[..n]);
            }
            break;
        }
    }
    String::from_utf8_lossy(&buf).into_owned()
}

fn find(h: &[u8], n: &[u8]) -> Option<usize> {
    h.windows(n.len()).position(|w| w == n)
}
