//! [`Live`]: the Foxglove WebSocket server of a run and the thread that feeds it.
//!
//! The producer (the control loop through a [`LiveTap`] on its `RunRecorder`, or a replay)
//! only copies messages into a bounded [`Queue`]; a publisher thread takes them out and logs
//! them on the SDK's channels, and the SDK hands them to each client's own bounded queue
//! (`client_backlog`, oldest dropped, not counted by the SDK). So the producer never waits
//! for the publisher, the network or a client.
//!
//! Channels: the run record's nine JSON channels exactly as the file has them (same topics,
//! schemas and bytes), plus, from `/saen/skin`, `/saen/skin/image` (`foxglove.RawImage`,
//! `rgb8`, the unfolded heat map) and `/saen/skin/scene` (`foxglove.SceneUpdate`, the taxels
//! as tiles on the links), both protobuf through the SDK. A client that subscribes to a scene
//! or skin channel gets its latest message at once (late joiners do not wait for the next).

use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use foxglove::schemas::{RawImage, SceneUpdate};
use foxglove::websocket::{ChannelView, Client, ServerListener};
use foxglove::{Channel, Context, PartialMetadata, RawChannel, Schema, WebSocketServer};
use saen_model::Robot;
use saen_record::MessageTap;
use saen_record::schema::{self, MESSAGE_ENCODING, SCHEMA_ENCODING};
use serde::Deserialize;

use crate::LiveError;
use crate::queue::{Queue, Slot};
use crate::skin::{SkinPicture, SkinScene};

/// Topic of the skin heat map image (`foxglove.RawImage`).
pub const SKIN_IMAGE: &str = "/saen/skin/image";
/// Topic of the taxel tiles in the 3-D scene (`foxglove.SceneUpdate`).
pub const SKIN_SCENE: &str = "/saen/skin/scene";
/// How long `finish` waits for clients to close.
const SHUTDOWN_WAIT: Duration = Duration::from_secs(1);
/// The default address: loopback only.
pub const DEFAULT_ADDR: &str = "127.0.0.1:8765";

/// How the live server is set up.
#[derive(Debug, Clone, PartialEq)]
pub struct LiveConfig {
    /// Messages the producer may be ahead of the publisher; beyond that the oldest is dropped.
    pub queue_messages: usize,
    /// Messages the SDK queues per client; beyond that its oldest is dropped.
    pub client_backlog: usize,
    /// Server name shown in Foxglove.
    pub name: String,
}

impl Default for LiveConfig {
    /// 4096 queued messages (about 1 s of a run at the seed's 5 ms period), 1024 per client.
    fn default() -> Self {
        Self {
            queue_messages: 4096,
            client_backlog: 1024,
            name: "saen".to_string(),
        }
    }
}

/// What a live session did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LiveSummary {
    /// Messages handed to the live queue.
    pub queued: u64,
    /// Of those, dropped (oldest first) because the publisher was behind.
    pub dropped: u64,
    /// Messages logged on the server's channels (record channels and skin channels).
    pub published: u64,
    /// Skin images drawn.
    pub skin_images: u64,
    /// Channel subscriptions clients made.
    pub subscriptions: u64,
}

struct Shared {
    queue: Queue,
    stop: AtomicBool,
    resend: AtomicBool,
    subscriptions: AtomicU64,
}

/// Hands a recorder's messages to the live server (see [`MessageTap`]): a copy into the
/// bounded queue, never a wait.
pub struct LiveTap(Arc<Shared>);

impl MessageTap for LiveTap {
    fn message(&mut self, topic: &'static str, log_time_ns: u64, data: &[u8]) {
        self.0.queue.push(topic, log_time_ns, data);
    }
}

struct Listener(Arc<Shared>);

impl ServerListener for Listener {
    fn on_subscribe(&self, _client: Client, channel: ChannelView) {
        self.0.subscriptions.fetch_add(1, Ordering::SeqCst);
        if [schema::SCENE, SKIN_IMAGE, SKIN_SCENE].contains(&channel.topic()) {
            self.0.resend.store(true, Ordering::SeqCst);
        }
    }
}

/// A running live server. Dropping it without [`finish`](Self::finish) stops it too.
pub struct Live {
    shared: Arc<Shared>,
    worker: Option<JoinHandle<Published>>,
    server: Option<foxglove::WebSocketServerHandle>,
    addr: SocketAddr,
}

#[derive(Debug, Default, Clone, Copy)]
struct Published {
    messages: u64,
    skin_images: u64,
}

impl Live {
    /// Starts the server on `addr` (port 0: a free port, see [`addr`](Self::addr)) and its
    /// publisher thread. `robot` lays out the skin picture and tiles; without it (a replay
    /// whose robot cannot be loaded) the skin channels stay silent.
    pub fn start(
        addr: SocketAddr,
        robot: Option<&Robot>,
        config: &LiveConfig,
    ) -> Result<Self, LiveError> {
        let ctx = Context::new();
        let mut channels = Vec::new();
        for spec in schema::channels() {
            let raw = ctx
                .channel_builder(spec.topic)
                .message_encoding(MESSAGE_ENCODING)
                .schema(Schema::new(
                    spec.schema_name,
                    SCHEMA_ENCODING,
                    spec.schema.to_string().into_bytes(),
                ))
                .build_raw()
                .map_err(|source| LiveError::Channel {
                    topic: spec.topic.to_string(),
                    source,
                })?;
            channels.push((spec.topic, raw));
        }
        let skin = match robot {
            Some(r) if !r.hand.taxels.is_empty() => Some(SkinOut {
                picture: SkinPicture::new(r).map_err(|source| LiveError::Skin { source })?,
                scene: SkinScene::new(r),
                image: ctx.channel_builder(SKIN_IMAGE).build::<RawImage>(),
                tiles: ctx.channel_builder(SKIN_SCENE).build::<SceneUpdate>(),
                pressure: vec![0.0; r.hand.taxels.len()],
                full_scale: 0.0,
                last_ns: None,
            }),
            _ => None,
        };
        let shared = Arc::new(Shared {
            queue: Queue::new(config.queue_messages),
            stop: AtomicBool::new(false),
            resend: AtomicBool::new(false),
            subscriptions: AtomicU64::new(0),
        });
        let server = WebSocketServer::new()
            .name(config.name.clone())
            .bind(addr.ip().to_string(), addr.port())
            .context(&ctx)
            .listener(Arc::new(Listener(Arc::clone(&shared))))
            .message_backlog_size(config.client_backlog.max(1))
            .start_blocking()
            .map_err(|source| LiveError::Start { addr, source })?;
        let bound = SocketAddr::new(addr.ip(), server.port());
        let mut publisher = Publisher {
            shared: Arc::clone(&shared),
            channels,
            skin,
            last_scene: None,
            published: Published::default(),
            _ctx: ctx,
        };
        let worker = std::thread::Builder::new()
            .name("saen-live".to_string())
            .spawn(move || publisher.run())
            .map_err(|source| LiveError::Io {
                path: "saen-live thread".into(),
                source,
            })?;
        Ok(Self {
            shared,
            worker: Some(worker),
            server: Some(server),
            addr: bound,
        })
    }

    /// The address the server listens on (with the port it got when asked for port 0).
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// A tap for a `RunRecorder` (`RunRecorder::stream` or `with_tap`).
    pub fn tap(&self) -> LiveTap {
        LiveTap(Arc::clone(&self.shared))
    }

    /// Queues one message on a record channel (`topic` from `saen_record::schema`); never
    /// waits. A topic the server does not have is published nowhere.
    pub fn publish(&self, topic: &'static str, log_time_ns: u64, data: &[u8]) {
        self.shared.queue.push(topic, log_time_ns, data);
    }

    /// Channel subscriptions made so far.
    pub fn subscriptions(&self) -> u64 {
        self.shared.subscriptions.load(Ordering::SeqCst)
    }

    /// Waits until a client has subscribed to something, or `timeout`, or `stop` is set;
    /// `true` if one did.
    pub fn wait_for_subscriber(&self, timeout: Duration, stop: &AtomicBool) -> bool {
        let until = Instant::now() + timeout;
        while self.subscriptions() == 0 {
            if Instant::now() >= until || stop.load(Ordering::SeqCst) {
                return false;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        true
    }

    /// Publishes what is still queued, stops the server and reports.
    pub fn finish(mut self) -> LiveSummary {
        self.stop()
    }

    fn stop(&mut self) -> LiveSummary {
        self.shared.queue.close();
        self.shared.stop.store(true, Ordering::SeqCst);
        let published = self
            .worker
            .take()
            .and_then(|w| w.join().ok())
            .unwrap_or_default();
        if let Some(server) = self.server.take() {
            // Closing waits for every client to close too; one that never reads never does,
            // so the wait is bounded and the rest left to finish in the background.
            let shutdown = server.stop();
            let (done, wait) = std::sync::mpsc::channel();
            let waiter = std::thread::Builder::new()
                .name("saen-live-stop".to_string())
                .spawn(move || {
                    shutdown.wait_blocking();
                    let _ = done.send(());
                });
            if waiter.is_ok() {
                let _ = wait.recv_timeout(SHUTDOWN_WAIT);
            }
        }
        let counts = self.shared.queue.counts();
        LiveSummary {
            queued: counts.pushed,
            dropped: counts.dropped,
            published: published.messages,
            skin_images: published.skin_images,
            subscriptions: self.subscriptions(),
        }
    }
}

impl Drop for Live {
    fn drop(&mut self) {
        if self.worker.is_some() || self.server.is_some() {
            let _ = self.stop();
        }
    }
}

/// The skin channels and what draws them.
struct SkinOut {
    picture: SkinPicture,
    scene: SkinScene,
    image: Channel<RawImage>,
    tiles: Channel<SceneUpdate>,
    pressure: Vec<f64>,
    /// Largest pressure seen so far (Pa): the colour scale only grows, so colours do not
    /// flicker from scan to scan.
    full_scale: f64,
    last_ns: Option<u64>,
}

/// `/saen/skin` as written by saen-record.
#[derive(Deserialize)]
struct SkinMsg {
    taxels: usize,
    index: Vec<usize>,
    pressure: Vec<Option<f64>>,
}

impl SkinOut {
    /// Redraws from one `/saen/skin` message; `false` if it does not fit this hand.
    fn scan(&mut self, ns: u64, data: &[u8]) -> bool {
        let Ok(msg) = serde_json::from_slice::<SkinMsg>(data) else {
            return false;
        };
        if msg.taxels != self.pressure.len() || msg.index.len() != msg.pressure.len() {
            return false;
        }
        self.pressure.fill(0.0);
        for (i, p) in msg.index.iter().zip(&msg.pressure) {
            if let Some(slot) = self.pressure.get_mut(*i) {
                *slot = p.unwrap_or(f64::NAN);
                if slot.is_finite() {
                    self.full_scale = self.full_scale.max(*slot);
                }
            }
        }
        self.last_ns = Some(ns);
        self.send(ns);
        true
    }

    fn send(&mut self, ns: u64) {
        let pressure = &self.pressure;
        let at = |t: usize| pressure.get(t).copied().unwrap_or(0.0);
        let meta = || PartialMetadata::with_log_time(ns);
        self.picture.draw(&at, self.full_scale);
        self.image
            .log_with_meta(&self.picture.raw_image(ns), meta());
        self.tiles
            .log_with_meta(&self.scene.update(ns, &at, self.full_scale), meta());
    }
}

struct Publisher {
    shared: Arc<Shared>,
    channels: Vec<(&'static str, Arc<RawChannel>)>,
    skin: Option<SkinOut>,
    last_scene: Option<(u64, Vec<u8>)>,
    published: Published,
    _ctx: Arc<Context>,
}

impl Publisher {
    fn run(&mut self) -> Published {
        let mut slot = Slot::default();
        loop {
            let got = self.shared.queue.pop(&mut slot, Duration::from_millis(50));
            if got {
                self.handle(&slot);
            }
            if self.shared.resend.swap(false, Ordering::SeqCst) {
                self.resend();
            }
            if !got && self.shared.stop.load(Ordering::SeqCst) && self.shared.queue.len() == 0 {
                return self.published;
            }
        }
    }

    fn handle(&mut self, slot: &Slot) {
        let Some((_, channel)) = self.channels.iter().find(|(t, _)| *t == slot.topic) else {
            return;
        };
        channel.log_with_meta(&slot.data, PartialMetadata::with_log_time(slot.log_time));
        self.published.messages += 1;
        if slot.topic == schema::SCENE {
            let (ns, bytes) = self.last_scene.get_or_insert_with(|| (0, Vec::new()));
            *ns = slot.log_time;
            bytes.clear();
            bytes.extend_from_slice(&slot.data);
        }
        if slot.topic == schema::SKIN
            && let Some(skin) = self.skin.as_mut()
            && skin.scan(slot.log_time, &slot.data)
        {
            self.published.messages += 2;
            self.published.skin_images += 1;
        }
    }

    /// The latest scene and skin again, for a client that just subscribed.
    fn resend(&mut self) {
        if let (Some((ns, bytes)), Some((_, channel))) = (
            self.last_scene.as_ref(),
            self.channels.iter().find(|(t, _)| *t == schema::SCENE),
        ) {
            channel.log_with_meta(bytes, PartialMetadata::with_log_time(*ns));
            self.published.messages += 1;
        }
        if let Some(skin) = self.skin.as_mut()
            && let Some(ns) = skin.last_ns
        {
            skin.send(ns);
            self.published.messages += 2;
        }
    }
}
