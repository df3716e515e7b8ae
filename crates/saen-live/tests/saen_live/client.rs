//! A small Foxglove WebSocket protocol client for the tests: subprotocol `foxglove.sdk.v1`,
//! the server's `advertise`, our `subscribe`, binary `MessageData` frames (op 1: u32
//! subscription id, u64 log time, payload, little-endian). Every read has a timeout and every
//! loop a deadline.

use std::collections::BTreeMap;
use std::io::ErrorKind;
use std::net::{SocketAddr, TcpStream};
use std::time::{Duration, Instant};

use tungstenite::client::IntoClientRequest;
use tungstenite::stream::MaybeTlsStream;
use tungstenite::{Message, WebSocket};

pub const SUBPROTOCOL: &str = "foxglove.sdk.v1";

/// An advertised channel.
#[derive(Debug, Clone)]
pub struct Advertised {
    pub topic: String,
    pub encoding: String,
    pub schema_name: String,
}

/// One received message.
#[derive(Debug, Clone)]
pub struct Received {
    pub topic: String,
    pub log_time: u64,
    pub payload: Vec<u8>,
}

pub struct Client {
    ws: WebSocket<MaybeTlsStream<TcpStream>>,
    pub channels: BTreeMap<u64, Advertised>,
    subscriptions: BTreeMap<u32, u64>,
    /// The connection ended.
    pub closed: bool,
}

impl Client {
    /// Connects, retrying until `within` (the server may still be starting).
    pub fn connect(addr: SocketAddr, within: Duration) -> Client {
        let until = Instant::now() + within;
        loop {
            let mut req = format!("ws://{addr}").into_client_request().unwrap();
            req.headers_mut()
                .insert("Sec-WebSocket-Protocol", SUBPROTOCOL.parse().unwrap());
            match tungstenite::connect(req) {
                Ok((ws, response)) => {
                    let proto = response
                        .headers()
                        .get("Sec-WebSocket-Protocol")
                        .and_then(|v| v.to_str().ok());
                    assert_eq!(
                        proto,
                        Some(SUBPROTOCOL),
                        "server must accept the subprotocol"
                    );
                    if let MaybeTlsStream::Plain(s) = ws.get_ref() {
                        s.set_read_timeout(Some(Duration::from_millis(100)))
                            .unwrap();
                    }
                    return Client {
                        ws,
                        channels: BTreeMap::new(),
                        subscriptions: BTreeMap::new(),
                        closed: false,
                    };
                }
                Err(e) if Instant::now() < until => {
                    let _ = e;
                    std::thread::sleep(Duration::from_millis(50));
                }
                Err(e) => panic!("cannot connect to {addr}: {e}"),
            }
        }
    }

    /// One frame, or `None` on a read timeout. Text frames update the channel table.
    fn next(&mut self) -> Option<Received> {
        let msg = match self.ws.read() {
            Ok(m) => m,
            Err(tungstenite::Error::Io(e))
                if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) =>
            {
                return None;
            }
            // The server went away (the run or replay ended): nothing more will come.
            Err(_) => {
                self.closed = true;
                return None;
            }
        };
        match msg {
            Message::Text(text) => {
                let v: serde_json::Value = serde_json::from_str(&text).unwrap();
                match v["op"].as_str() {
                    Some("advertise") => {
                        for c in v["channels"].as_array().unwrap() {
                            let s = |k: &str| c[k].as_str().unwrap_or_default().to_string();
                            self.channels.insert(
                                c["id"].as_u64().unwrap(),
                                Advertised {
                                    topic: s("topic"),
                                    encoding: s("encoding"),
                                    schema_name: s("schemaName"),
                                },
                            );
                        }
                    }
                    Some("unadvertise") => {
                        for id in v["channelIds"].as_array().unwrap() {
                            self.channels.remove(&id.as_u64().unwrap());
                        }
                    }
                    _ => {}
                }
                None
            }
            Message::Binary(b) => {
                assert!(b.len() >= 13, "message data frame too short");
                assert_eq!(b[0], 1, "binary op must be MessageData");
                let sub = u32::from_le_bytes(b[1..5].try_into().unwrap());
                let log_time = u64::from_le_bytes(b[5..13].try_into().unwrap());
                // A message may still arrive after its channel was unadvertised (at shutdown).
                let channel = self.subscriptions.get(&sub)?;
                Some(Received {
                    topic: self.channels.get(channel)?.topic.clone(),
                    log_time,
                    payload: b[13..].to_vec(),
                })
            }
            _ => None,
        }
    }

    /// Reads until `topics` are all advertised (or panics at `within`).
    pub fn wait_for_channels(&mut self, topics: &[&str], within: Duration) {
        let until = Instant::now() + within;
        while !topics
            .iter()
            .all(|t| self.channels.values().any(|c| c.topic == *t))
        {
            assert!(
                Instant::now() < until && !self.closed,
                "not advertised in time: {topics:?}"
            );
            let _ = self.next();
        }
    }

    /// Subscribes to every advertised channel whose topic is in `topics` (all if empty).
    pub fn subscribe(&mut self, topics: &[&str]) {
        let mut subs = Vec::new();
        for (id, c) in &self.channels {
            if topics.is_empty() || topics.contains(&c.topic.as_str()) {
                let sub = self.subscriptions.len() as u32 + 1;
                self.subscriptions.insert(sub, *id);
                subs.push(serde_json::json!({ "id": sub, "channelId": id }));
            }
        }
        let msg = serde_json::json!({ "op": "subscribe", "subscriptions": subs });
        self.ws.send(Message::text(msg.to_string())).unwrap();
    }

    /// Collects messages until `done` says so or `within` passes (then returns what came).
    pub fn collect(
        &mut self,
        within: Duration,
        mut done: impl FnMut(&[Received]) -> bool,
    ) -> Vec<Received> {
        let until = Instant::now() + within;
        let mut got = Vec::new();
        while Instant::now() < until && !self.closed && !done(&got) {
            if let Some(r) = self.next() {
                got.push(r);
            }
        }
        got
    }
}

/// A client that completes the handshake, subscribes to everything and then never reads:
/// its socket fills and the server must keep going.
pub fn never_reading(addr: SocketAddr, within: Duration) -> Client {
    let mut c = Client::connect(addr, within);
    c.wait_for_channels(&["/tf", "/scene"], within);
    c.subscribe(&[]);
    c
}
