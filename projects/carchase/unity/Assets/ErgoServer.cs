// ErgoServer.cs — the TCP server through which an ERGO program drives a Unity object (Section 9.2.1).
using System;
using System.Collections.Generic;
using System.Net;
using System.Net.Sockets;
using System.Text;
using System.Threading;

// Listens on 127.0.0.1:8123 (unless told otherwise) and serves one ERGO
// program at a time. A background thread accepts the program and reads its
// lines; the game's main thread calls Update once a frame, which takes at
// most one endogenous action (hasData, then getEndogenous). signalExogenous
// queues an exogenous action, which a writer thread sends. When the program
// goes away, or sends garbage (see ErgoLineFramer), its connection is closed
// and the next program may connect; the game goes on meanwhile. A program
// that connects while another is connected is sent why it is refused
// (ErgoProtocol.Refusal) and closed at once.
//
// Invariants: `actions`, `reports` and `client` are the only state the
// threads share, each changed under its own lock, and no thread holds two
// of these locks at once; Update is the only place hasData changes; reports
// made while no program is connected are dropped (they would be stale by
// the time one connects).
public class ErgoServer {
    public const int DefaultPort = 8123;

    private readonly string host;
    private readonly int port;
    private readonly int maxLine;
    private TcpListener listener;
    private Thread acceptThread;
    private volatile bool running;

    private readonly object clientLock = new object();
    private volatile TcpClient client;   // changed under clientLock; read anywhere
    private string clientPeer;           // where client connected from
    private int clients;

    private readonly Queue<string> actions = new Queue<string>();
    private readonly Queue<string> reports = new Queue<string>();
    private string current;

    // Where log lines go (Debug.Log in the game).
    public Action<string> log = message => UnityEngine.Debug.Log(message);

    public ErgoServer(int port = DefaultPort, string host = "127.0.0.1",
                      int maxLine = ErgoLineFramer.DefaultMaxLine) {
        this.port = port;
        this.host = host;
        this.maxLine = maxLine;
    }

    // True after an Update that took an endogenous action.
    public bool hasData { get; private set; }

    // The port listened on (the one chosen by the system when given 0).
    public int Port { get; private set; }

    // Whether an ERGO program is connected.
    public bool connected {
        get { lock (clientLock) return client != null; }
    }

    // How many programs have connected so far.
    public int connections {
        get { lock (clientLock) return clients; }
    }

    public void Start() {
        listener = new TcpListener(IPAddress.Parse(host), port);
        listener.Start();
        Port = ((IPEndPoint)listener.LocalEndpoint).Port;
        running = true;
        acceptThread = new Thread(AcceptLoop);
        acceptThread.IsBackground = true;
        acceptThread.Start();
        log("ErgoServer: listening on " + host + ":" + Port);
    }

    public void Stop() {
        running = false;
        if (listener != null) listener.Stop();
        Drop();
        if (acceptThread != null) acceptThread.Join(2000);
        lock (reports) Monitor.PulseAll(reports);
    }

    // Once a frame: takes the next endogenous action, if one has come.
    public void Update() {
        lock (actions) {
            hasData = actions.Count > 0;
            current = hasData ? actions.Dequeue() : null;
        }
    }

    // The endogenous action taken by the last Update (when hasData).
    public string getEndogenous() {
        return current;
    }

    // The name the JoyRide car's script of the book uses.
    public string getEndogenousAct() {
        return getEndogenous();
    }

    // Sends an exogenous action, such as (object-detect! 12.5), to the program.
    public void signalExogenous(string act) {
        lock (clientLock) {
            if (client == null) return;
        }
        lock (reports) {
            reports.Enqueue(act);
            Monitor.Pulse(reports);
        }
    }

    private void AcceptLoop() {
        while (running) {
            TcpClient next;
            try {
                next = listener.AcceptTcpClient();
            } catch (Exception) {
                if (!running) return;
                continue;
            }
            bool busy;
            int number;
            string peer, driving;
            try {
                peer = next.Client.RemoteEndPoint.ToString();
            } catch (Exception) {   // gone already
                next.Close();
                continue;
            }
            lock (clientLock) {
                busy = client != null;
                number = busy ? clients : clients + 1;
                driving = clientPeer;
            }
            if (busy) {
                log("ErgoServer: refusing " + peer + " while program " + number + " drives");
                string refusal = ErgoProtocol.Refusal(number, driving);
                var refuse = new Thread(() => Refuse(next, refusal));
                refuse.IsBackground = true;
                refuse.Start();
                continue;
            }
            lock (reports) reports.Clear();   // none are left from the last program
            lock (clientLock) {
                client = next;
                clientPeer = peer;
                clients = number;
            }
            log("ErgoServer: a connection from ERGO (program " + number + ")");
            var session = new Thread(() => Serve(next, number));
            session.IsBackground = true;
            session.Start();
        }
    }

    // Sends a refused program why, then closes its connection once it has
    // closed its end or a second has passed (closing at once, with its lines
    // unread, could reset the connection before it reads why).
    private static void Refuse(TcpClient c, string refusal) {
        try {
            NetworkStream stream = c.GetStream();
            byte[] bytes = Encoding.UTF8.GetBytes(refusal + "\n");
            stream.Write(bytes, 0, bytes.Length);
            c.Client.Shutdown(SocketShutdown.Send);
            c.ReceiveTimeout = 1000;
            var drain = new byte[4096];
            while (stream.Read(drain, 0, drain.Length) > 0) {}
        } catch (Exception) {
            // gone, or a second has passed
        } finally {
            c.Close();
        }
    }

    // One program's session, on its own thread (and a writer thread).
    private void Serve(TcpClient c, int number) {
        string how;
        try {
            c.NoDelay = true;
            var writer = new Thread(() => WriteLoop(c));
            writer.IsBackground = true;
            writer.Start();
            how = ReadLoop(c);
            Drop(c);
            writer.Join(2000);
        } catch (Exception e) {   // the game stopped while the session began
            Drop(c);
            how = e.Message;
        }
        log("ErgoServer: program " + number + " is gone: " + how + (running ? "; waiting for another" : ""));
    }

    // Reads the program's lines into `actions` until it goes; says why it went.
    private string ReadLoop(TcpClient c) {
        var framer = new ErgoLineFramer(maxLine);
        var buffer = new byte[4096];
        try {
            NetworkStream stream = c.GetStream();
            for (;;) {
                int n = stream.Read(buffer, 0, buffer.Length);
                List<string> lines = n > 0 ? framer.Feed(buffer, n) : new List<string>();
                if (n == 0) {
                    string last = framer.Finish();
                    if (last != null) lines.Add(last);
                }
                Take(lines);
                if (framer.Garbage != null) return "it sent garbage (" + framer.Garbage + ")";
                if (n == 0) return "the program closed the connection";
            }
        } catch (Exception e) {
            return running ? "the connection failed: " + e.Message : "the game is stopping";
        }
    }

    private void Take(List<string> lines) {
        lock (actions) {
            foreach (string line in lines) {
                string act = ErgoProtocol.ActionOf(line);
                if (act != null) actions.Enqueue(act);
            }
        }
    }

    // Sends the queued reports to c while it is the program connected.
    private void WriteLoop(TcpClient c) {
        try {
            NetworkStream stream = c.GetStream();
            for (;;) {
                string act;
                lock (reports) {
                    while (reports.Count == 0 && IsCurrent(c)) Monitor.Wait(reports, 200);
                    if (!IsCurrent(c)) return;
                    act = reports.Dequeue();
                }
                byte[] bytes = Encoding.UTF8.GetBytes(act + "\n");
                stream.Write(bytes, 0, bytes.Length);
            }
        } catch (Exception) {   // c failed, or was closed before this thread began
            Drop(c);
        }
    }

    private bool IsCurrent(TcpClient c) {
        return client == c && running;
    }

    // Closes the connection c (by default, the program's) and, when c is the
    // program's, forgets the reports it has not been sent; the actions it
    // sent are still taken. A session's threads drop only their own
    // connection: a writer thread that fails late must not drop the next
    // program. (The two locks are never held together.)
    private void Drop(TcpClient c = null) {
        bool current;
        lock (clientLock) {
            if (c == null) c = client;
            current = c != null && client == c;
            if (current) client = null;
        }
        if (c != null) c.Close();
        if (!current) return;
        lock (reports) {
            reports.Clear();
            Monitor.PulseAll(reports);
        }
    }
}
