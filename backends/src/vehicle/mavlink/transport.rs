//! The byte pipes a MAVLink link runs over: UDP (listening or sending), TCP (connecting) and
//! a serial port, each opened as a receive half and a send half so that one task can wait
//! for bytes while another sends.

use std::io::{self, Read};
use std::net::SocketAddr;
use std::sync::{Arc, Mutex};

use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpStream, UdpSocket, lookup_host, tcp};
use tokio::sync::mpsc;

use super::config::Connection;

/// The receive half.
pub enum Rx {
    /// A datagram socket; `peer` learns who to answer (udpin).
    Udp {
        /// The socket.
        socket: Arc<UdpSocket>,
        /// The peer replies go to.
        peer: Arc<Mutex<Option<SocketAddr>>>,
    },
    /// A TCP stream's read half.
    Tcp(tcp::OwnedReadHalf),
    /// Bytes read from a serial port by a blocking thread.
    Serial(mpsc::Receiver<io::Result<Vec<u8>>>),
}

/// The send half.
pub enum Tx {
    /// A datagram socket: to the fixed peer (udpout) or the last one heard (udpin).
    Udp {
        /// The socket.
        socket: Arc<UdpSocket>,
        /// Where datagrams go; nothing is sent before it is known.
        peer: Arc<Mutex<Option<SocketAddr>>>,
    },
    /// A TCP stream's write half.
    Tcp(tcp::OwnedWriteHalf),
    /// Bytes handed to the serial port's writing thread.
    Serial(std::sync::mpsc::Sender<Vec<u8>>),
}

/// Opens `connection`.
pub async fn open(connection: &Connection) -> io::Result<(Rx, Tx)> {
    match connection {
        Connection::UdpIn(addr) => {
            let socket = Arc::new(UdpSocket::bind(resolve(addr).await?).await?);
            let peer = Arc::new(Mutex::new(None));
            Ok((
                Rx::Udp {
                    socket: socket.clone(),
                    peer: peer.clone(),
                },
                Tx::Udp { socket, peer },
            ))
        }
        Connection::UdpOut(addr) => {
            let to = resolve(addr).await?;
            let any: SocketAddr = if to.is_ipv4() {
                ([0, 0, 0, 0], 0).into()
            } else {
                ([0u16; 8], 0).into()
            };
            let socket = Arc::new(UdpSocket::bind(any).await?);
            let peer = Arc::new(Mutex::new(Some(to)));
            Ok((
                Rx::Udp {
                    socket: socket.clone(),
                    peer: Arc::new(Mutex::new(None)),
                },
                Tx::Udp { socket, peer },
            ))
        }
        Connection::TcpOut(addr) => {
            let stream = TcpStream::connect(resolve(addr).await?).await?;
            stream.set_nodelay(true)?;
            let (r, w) = stream.into_split();
            Ok((Rx::Tcp(r), Tx::Tcp(w)))
        }
        Connection::Serial { path, baud } => open_serial(path, *baud),
    }
}

async fn resolve(addr: &str) -> io::Result<SocketAddr> {
    lookup_host(addr).await?.next().ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::NotFound,
            format!("`{addr}` resolves to no address"),
        )
    })
}

fn open_serial(path: &str, baud: u32) -> io::Result<(Rx, Tx)> {
    let port = serialport::new(path, baud)
        .timeout(std::time::Duration::from_millis(100))
        .open()
        .map_err(io::Error::other)?;
    let mut reader = port.try_clone().map_err(io::Error::other)?;
    let mut writer = port;
    let (rx_tx, rx) = mpsc::channel(64);
    std::thread::spawn(move || pump(&mut reader, &rx_tx));
    let (tx, tx_rx) = std::sync::mpsc::channel::<Vec<u8>>();
    std::thread::spawn(move || {
        while let Ok(bytes) = tx_rx.recv() {
            if std::io::Write::write_all(&mut writer, &bytes).is_err() {
                return;
            }
        }
    });
    Ok((Rx::Serial(rx), Tx::Serial(tx)))
}

/// Reads the serial port into `out` until the port fails or nobody listens any more.
fn pump(reader: &mut impl Read, out: &mpsc::Sender<io::Result<Vec<u8>>>) {
    let mut buf = [0u8; 512];
    loop {
        let chunk = match reader.read(&mut buf) {
            Ok(0) => Err(io::Error::from(io::ErrorKind::UnexpectedEof)),
            Ok(n) => Ok(buf[..n].to_vec()),
            // The port is exclusive: once the link task has let go of the receiver, the
            // thread lets go of the port, so that it can be opened again.
            Err(e) if e.kind() == io::ErrorKind::TimedOut => {
                if out.is_closed() {
                    return;
                }
                continue;
            }
            Err(e) => Err(e),
        };
        let fatal = chunk.is_err();
        if out.blocking_send(chunk).is_err() || fatal {
            return;
        }
    }
}

impl Rx {
    /// Waits for bytes (cancel-safe): how many, and from where for a datagram.
    pub async fn recv(&mut self, buf: &mut Vec<u8>) -> io::Result<Option<SocketAddr>> {
        buf.clear();
        match self {
            Rx::Udp { socket, .. } => {
                buf.resize(2048, 0);
                let (n, from) = socket.recv_from(buf).await?;
                buf.truncate(n);
                Ok(Some(from))
            }
            Rx::Tcp(r) => {
                buf.resize(2048, 0);
                let n = r.read(buf).await?;
                buf.truncate(n);
                if n == 0 {
                    return Err(io::Error::new(
                        io::ErrorKind::UnexpectedEof,
                        "the other end closed the connection",
                    ));
                }
                Ok(None)
            }
            Rx::Serial(chunks) => match chunks.recv().await {
                Some(chunk) => {
                    buf.extend(chunk?);
                    Ok(None)
                }
                None => Err(io::Error::from(io::ErrorKind::BrokenPipe)),
            },
        }
    }

    /// Answers go to `from` from now on (udpin: the vehicle is whoever speaks as it).
    pub fn learn_peer(&self, from: SocketAddr) {
        if let Rx::Udp { peer, .. } = self {
            let mut p = peer.lock().unwrap_or_else(|e| e.into_inner());
            *p = Some(from);
        }
    }

    /// True for a datagram socket: its errors (a refused datagram) end nothing.
    pub fn is_datagram(&self) -> bool {
        matches!(self, Rx::Udp { .. })
    }
}

impl Tx {
    /// Sends one frame; a datagram socket with no peer yet sends nothing.
    pub async fn send(&mut self, bytes: &[u8]) -> io::Result<()> {
        match self {
            Tx::Udp { socket, peer } => {
                let to = *peer.lock().unwrap_or_else(|e| e.into_inner());
                if let Some(to) = to {
                    socket.send_to(bytes, to).await?;
                }
                Ok(())
            }
            Tx::Tcp(w) => w.write_all(bytes).await,
            Tx::Serial(tx) => tx
                .send(bytes.to_vec())
                .map_err(|_| io::Error::from(io::ErrorKind::BrokenPipe)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A serial port with nothing to say: every read times out.
    struct Quiet;

    impl Read for Quiet {
        fn read(&mut self, _: &mut [u8]) -> io::Result<usize> {
            std::thread::sleep(std::time::Duration::from_millis(5));
            Err(io::Error::from(io::ErrorKind::TimedOut))
        }
    }

    #[test]
    fn a_quiet_port_is_let_go_once_nobody_listens() {
        let (out, rx) = mpsc::channel(4);
        let reader = std::thread::spawn(move || pump(&mut Quiet, &out));
        std::thread::sleep(std::time::Duration::from_millis(30));
        assert!(!reader.is_finished(), "still listened to");
        drop(rx);
        let gone = std::time::Instant::now();
        while !reader.is_finished() {
            assert!(
                gone.elapsed() < std::time::Duration::from_secs(2),
                "the reading thread kept the port"
            );
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
    }
}
