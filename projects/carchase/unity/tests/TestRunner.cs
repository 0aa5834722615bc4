// TestRunner.cs — a very small test runner for the Unity scripts: named checks, a summary, an exit status.
using System;
using System.Collections.Generic;
using System.Reflection;

// A test is a static method of a class named *Tests, marked [Check]; it
// passes when it returns and fails when it throws. Prints "ok - NAME" or
// "FAIL - NAME: why" for each and ends with the count; exits 1 on a failure.
[AttributeUsage(AttributeTargets.Method)]
public class CheckAttribute : Attribute {
    public readonly string Name;
    public CheckAttribute(string name) { Name = name; }
}

public class CheckFailed : Exception {
    public CheckFailed(string message) : base(message) {}
}

public static class Assert {
    public static void True(bool condition, string what) {
        if (!condition) throw new CheckFailed(what);
    }
    public static void Equal<T>(T expected, T actual, string what) {
        if (!EqualityComparer<T>.Default.Equals(expected, actual))
            throw new CheckFailed(what + ": expected " + Show(expected) + ", got " + Show(actual));
    }
    private static string Show(object o) {
        return o == null ? "null" : o is string ? "\"" + o + "\"" : o.ToString();
    }
}

// Calls a script's message methods (Awake, Start, Update, OnTriggerEnter...),
// as Unity would; scripts declare them private.
public static class Life {
    public static void Call(object script, string message, params object[] args) {
        MethodInfo m = script.GetType().GetMethod(message,
            BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic);
        if (m == null) throw new CheckFailed(script.GetType().Name + " has no " + message);
        m.Invoke(script, args);
    }
}

public static class TestRunner {
    public static int Main(string[] args) {
        int passed = 0, failed = 0;
        foreach (Type t in typeof(TestRunner).Assembly.GetTypes()) {
            if (!t.Name.EndsWith("Tests")) continue;
            foreach (MethodInfo m in t.GetMethods(BindingFlags.Static | BindingFlags.Public)) {
                var check = (CheckAttribute)Attribute.GetCustomAttribute(m, typeof(CheckAttribute));
                if (check == null) continue;
                if (args.Length > 0 && check.Name.IndexOf(args[0], StringComparison.Ordinal) < 0) continue;
                var clock = System.Diagnostics.Stopwatch.StartNew();
                try {
                    m.Invoke(null, null);
                    Console.WriteLine("ok - " + check.Name + " (" + clock.ElapsedMilliseconds + " ms)");
                    passed++;
                } catch (TargetInvocationException e) {
                    Console.WriteLine("FAIL - " + check.Name + ": " + e.InnerException.Message);
                    if (!(e.InnerException is CheckFailed)) Console.WriteLine(e.InnerException.StackTrace);
                    failed++;
                }
            }
        }
        Console.WriteLine(passed + " passed, " + failed + " failed");
        return failed > 0 || passed == 0 ? 1 : 0;
    }
}
