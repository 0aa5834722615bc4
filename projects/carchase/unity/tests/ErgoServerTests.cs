// ErgoServerTests.cs — the ErgoServer over real loopback sockets: actions in, reports out, faults.
using System.Collections.Generic;

public static class ErgoServerTests {
    static ErgoServer StartServer() {
        var s = new ErgoServer(0);
        s.log = message => { };
        s.Start();
        return s;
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
        ErgoServer s = StartServer();
        try {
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
        } finally {
            s.Stop();
        }
    }

    [Check("server: blank lines and comments are no actions; others are handed on as they are")]
    public static void BlankAndUnknown() {
        ErgoServer s = StartServer();
        try {
            using (var ergo = new Loopback(s.Port)) {
                ergo.Send("\n  ; nothing\n  fly!  \nstop!\n");
                Assert.Equal("fly!", NextAction(s), "an unknown action, trimmed (the car ignores it)");
                Assert.Equal("stop!", NextAction(s), "then stop!");
            }
        } finally {
            s.Stop();
        }
    }

    [Check("server: signalExogenous sends a line to the program")]
    public static void Reports() {
        ErgoServer s = StartServer();
        try {
            using (var ergo = new Loopback(s.Port)) {
                Assert.True(Loopback.WaitUntil(() => s.connected), "the program is connected");
                s.signalExogenous(ErgoProtocol.ObjectDetected(42.5));
                s.signalExogenous(ErgoProtocol.ObjectGone);
                Assert.Equal("(object-detect! 42.5)", ergo.ReadLine(), "the first report");
                Assert.Equal("(object-detect! 0)", ergo.ReadLine(), "the second report");
            }
        } finally {
            s.Stop();
        }
    }

    [Check("server: a dropped program is replaced by the next; reports made meanwhile are dropped")]
    public static void DroppedClient() {
        ErgoServer s = StartServer();
        try {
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
        } finally {
            s.Stop();
        }
    }

    [Check("server: garbage closes the connection; the next program drives")]
    public static void Garbage() {
        ErgoServer s = StartServer();
        try {
            using (var bad = new Loopback(s.Port)) {
                bad.Send("go!\n\u0000\u0001\u00ff junk\n");
                Assert.True(bad.ClosedByServer(), "the server closes the connection");
            }
            Assert.Equal("go!", NextAction(s), "the action before the garbage was taken");
            using (var good = new Loopback(s.Port)) {
                good.Send("reverse!\n");
                Assert.Equal("reverse!", NextAction(s), "the next program is served");
            }
        } finally {
            s.Stop();
        }
    }

    [Check("server: a second program is closed at once; the first drives on")]
    public static void SecondClient() {
        ErgoServer s = StartServer();
        try {
            using (var first = new Loopback(s.Port)) {
                Assert.True(Loopback.WaitUntil(() => s.connected), "the first program is connected");
                using (var second = new Loopback(s.Port)) {
                    Assert.True(second.ClosedByServer(), "the second is closed");
                }
                first.Send("go!\n");
                Assert.Equal("go!", NextAction(s), "the first program is still served");
            }
        } finally {
            s.Stop();
        }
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
