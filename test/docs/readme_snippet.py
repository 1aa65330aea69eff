"""The README's stage-by-stage code is examples/stage_by_stage.cpp's, which the example test
compiles and runs on a Point_set_3 and a vector of pairs: the README's text cannot rot.

    readme_snippet.py README.md examples/stage_by_stage.cpp
"""
import sys


def readme_block(text):
    start = text.index("The stages one by one")
    begin = text.index("```cpp\n", start) + len("```cpp\n")
    return text[begin:text.index("```", begin)].splitlines()


def example_block(text):
    begin = text.index("// [stages]\n") + len("// [stages]\n")
    lines = text[begin:text.index("// [stages]", begin)].rstrip().splitlines()
    return [line[2:] if line.startswith("  ") else line for line in lines]


def main():
    readme = readme_block(open(sys.argv[1], encoding="utf-8").read())
    example = example_block(open(sys.argv[2], encoding="utf-8").read())
    if [l.rstrip() for l in readme] != [l.rstrip() for l in example]:
        print("README.md's stage snippet differs from %s:" % sys.argv[2])
        for a, b in zip(readme + [""] * len(example), example + [""] * len(readme)):
            if a != b:
                print("  README : " + a + "\n  example: " + b)
        return 1
    print("README.md quotes %s (%d lines)" % (sys.argv[2], len(example)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
