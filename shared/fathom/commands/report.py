"""``fathom report bandwidth FILE``: the link's accounting as markdown and a PNG plot."""

NAME = "report"
HELP = "render reports from run outputs (bandwidth: the link's accounting JSON)"


def add_arguments(parser) -> None:
    sub = parser.add_subparsers(dest="report", metavar="<report>", required=True)
    bw = sub.add_parser("bandwidth", help="link accounting JSON -> markdown table + PNG plot")
    bw.add_argument("file", help="the link's stats JSON (written when fathom link stops)")
    bw.add_argument("--out", help="output folder (default: beside FILE)")


def run(args) -> int:
    from fathom.services.link.report import bandwidth_report

    md, png = bandwidth_report(args.file, args.out)
    print(md.read_text(), end="")
    print(f"\nwrote {md} and {png}")
    return 0
