// ErgoServerTests.cs — the ErgoServer over real loopback sockets: actions in, reports out, faults.
using System;

public static class ErgoServerTests {
    static ErgoServer StartServer() {
        var s = new ErgoServer(0);
        s.log = message => { };
        s.Start();
        return s;
    }

    // Runs a check against a server on a free port, stopped whatever happens.
    static void WithServer(Action<ErgoServer> check) {
        ErgoServer server = StartServer();
        try {
            check(server);
        } finally {
            server.Stop();
        }
    }

    // Runs frames (Update) until one takes an action; returns it, or null.
    static string NextAction(ErgoServer s) {
        string act = null;
        Loopback.WaitUntil(() => {
            s.Update();
            if (s.hasData) act = s.getEndogenous();
            return s.hasData;
        });
        return act;
    }

    [Check("server: the actions come one a frame, in order")]
    public static void OneActionPerFrame() {
        WithServer(s => {
            using (var ergo = new Loopback(s.Port)) {
                ergo.Send("go!\nright-turn!\n");
                Assert.Equal("go!", NextAction(s), "the first action");
                s.Update();
                Assert.True(s.hasData, "the second action is there at the next frame");
                Assert.Equal("right-turn!", s.getEndogenousAct(), "the book's name for getEndogenous");
                s.Update();
                Assert.True(!s.hasData, "no third action");
                Assert.Equal(null, s.getEndogenous(), "nothing to get");
            }
        });
    }

    [Check("server: blank lines and comments are no actions; others are handed on as they are")]
    public static void BlankAndUnknown() {
        WithServer(s => {
            using (var ergo = new Loopback(s.Port)) {
                ergo.Send("\n  ; nothing\n  fly!  \nstop!\n");
                Assert.Equal("fly!", NextAction(s), "an unknown action, trimmed (the car ignores it)");
                Assert.Equal("stop!", NextAction(s), "then stop!");
            }
        });
    }

    [Check("server: signalExogenous sends a line to the program")]
    public static void Reports() {
        WithServer(s => {
            using (var ergo = new Loopback(s.Port)) {
                Assert.True(Loopback.WaitUntil(() => s.connected), "the program is connected");
                s.signalExogenous(ErgoProtocol.ObjectDetected(42.5));
                s.signalExogenous(ErgoProtocol.ObjectGone);
                Assert.Equal("(object-detect! 42.5)", ergo.ReadLine(), "the first report");
                Assert.Equal("(object-detect! 0)", ergo.ReadLine(), "the second report");
            }
        });
    }

    [Check("server: a dropped program is replaced by the next; reports made meanwhile are dropped")]
    public static void DroppedClient() {
        WithServer(s => {
            using (var first = new Loopback(s.Port)) {
                first.Send("go!\n");
                Assert.Equal("go!", NextAction(s), "the first program's action");
            }
            Assert.True(Loopback.WaitUntil(() => !s.connected), "the server sees the program go");
            s.signalExogenous("(object-detect! 9.0)");   // no one to hear it
            using (var second = new Loopback(s.Port)) {
                Assert.True(Loopback.WaitUntil(() => s.connected && s.connections == 2), "the second program is connected");
                second.Send("stop!\n");
                Assert.Equal("stop!", NextAction(s), "the second program's action");
                s.signalExogenous(ErgoProtocol.ObjectGone);
                Assert.Equal("(object-detect! 0)", second.ReadLine(), "only the report made after it came");
            }
        });
    }

    [Check("server: garbage closes the connection; the next program drives")]
    public static void Garbage() {
        WithServer(s => {
            using (var bad = new Loopback(s.Port)) {
                bad.Send("go!\n\u0000\u0001\u00ff junk\n");
                Assert.True(bad.ClosedByServer(), "the server closes the connection");
            }
            Assert.Equal("go!", NextAction(s), "the action before the garbage was taken");
            using (var good = new Loopback(s.Port)) {
                good.Send("reverse!\n");
                Assert.Equal("reverse!", NextAction(s), "the next program is served");
            }
        });
    }

    [Check("server: a second program is told why and closed at once; the first drives on")]
    public static void SecondClient() {
        WithServer(s => {
            using (var first = new Loopback(s.Port)) {
                Assert.True(Loopback.WaitUntil(() => s.connected), "the first program is connected");
                using (var second = new Loopback(s.Port)) {
                    Assert.Equal(ErgoProtocol.Refusal(1, first.LocalEnd), second.ReadLine(), "why it is refused");
                    Assert.True(second.ClosedByServer(), "the second is closed");
                }
                first.Send("go!\n");
                Assert.Equal("go!", NextAction(s), "the first program is still served");
            }
        });
    }

    [Check("server: Stop closes the connection and frees the port")]
    public static void StopFreesPort() {
        ErgoServer s = StartServer();
        int port = s.Port;
        var ergo = new Loopback(port);
        Assert.True(Loopback.WaitUntil(() => s.connected), "connected");
        s.Stop();
        Assert.True(ergo.ClosedByServer(), "the program sees the end");
        ergo.Dispose();
        var again = new ErgoServer(port);
        again.log = message => { };
        again.Start();
        again.Stop();
    }
}
