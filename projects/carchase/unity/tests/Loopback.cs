// Loopback.cs — an ERGO program's end of the connection, for the tests: lines out, lines in, bounded waits.
using System;
using System.IO;
using System.Net.Sockets;
using System.Text;
using System.Threading;

public class Loopback : IDisposable {
    public const int WaitMillis = 5000;

    private readonly TcpClient client;
    private readonly NetworkStream stream;
    private readonly StreamReader reader;

    public Loopback(int port) {
        client = new TcpClient("127.0.0.1", port);
        client.NoDelay = true;
        stream = client.GetStream();
        stream.ReadTimeout = WaitMillis;
        reader = new StreamReader(stream, Encoding.UTF8);
    }

    // This end's address, "127.0.0.1:40312", as the server sees the peer.
    public string LocalEnd {
        get { return client.Client.LocalEndPoint.ToString(); }
    }

    public void Send(string text) {
        byte[] b = Encoding.UTF8.GetBytes(text);
        stream.Write(b, 0, b.Length);
    }

    // The next line from the server; null at the end of the stream; throws
    // after WaitMillis.
    public string ReadLine() {
        return reader.ReadLine();
    }

    // Whether the server closed the connection (end of file, or a reset,
    // within WaitMillis).
    public bool ClosedByServer() {
        try {
            return reader.ReadLine() == null;
        } catch (IOException e) {
            var s = e.InnerException as SocketException;
            return s == null || s.SocketErrorCode != SocketError.TimedOut;
        }
    }

    public void Dispose() {
        client.Close();
    }

    // Waits until the condition holds (true) or WaitMillis pass (false).
    public static bool WaitUntil(Func<bool> condition) {
        DateTime end = DateTime.UtcNow.AddMilliseconds(WaitMillis);
        while (DateTime.UtcNow < end) {
            if (condition()) return true;
            Thread.Sleep(5);
        }
        return condition();
    }
}
