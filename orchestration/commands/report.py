"""``fathom report bandwidth RUN|FILE``: the link's accounting as markdown and a PNG plot."""

NAME = "report"
HELP = "render reports from run outputs: bandwidth (the link's accounting JSON), compare (runs side by side)"


def add_arguments(parser) -> None:
    sub = parser.add_subparsers(dest="report", metavar="<report>", required=True)
    bw = sub.add_parser("bandwidth", help="a run's link accounting -> markdown table + PNG plot")
    bw.add_argument("file", metavar="RUN|FILE",
                    help="a run folder (runs/<id>: its link_stats.json, with its mode changes and cuts marked) "
                         "or the link's stats JSON (written when fathom link stops)")
    bw.add_argument("--out", help="output folder (default: beside the stats file)")
    cmp_ = sub.add_parser("compare", help="runs side by side: bandwidth per mode (e.g. mixed vs direct)")
    cmp_.add_argument("runs", nargs="+", help="run folders (runs/<id>) or result.json files")
    cmp_.add_argument("--out", help="also write the table to this markdown file")


def run(args) -> int:
    if args.report == "compare":
        from pathlib import Path

        from fathom.orchestration.runner.compare import compare_markdown

        md = compare_markdown([Path(r) for r in args.runs])
        print(md, end="")
        if args.out:
            Path(args.out).write_text(md)
        return 0
    from fathom.services.link.report import bandwidth_report

    md, png = bandwidth_report(args.file, args.out)
    print(md.read_text(), end="")
    print(f"\nwrote {md} and {png}")
    return 0
