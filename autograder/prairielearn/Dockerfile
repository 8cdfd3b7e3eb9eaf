# The PrairieLearn external-grader image: Debian 12 with fiatlux built in /fiatlux.
#   docker build -f autograder/prairielearn/Dockerfile -t COURSE/fiatlux-grader .   (from the repo root)
# Question info.json:
#   "externalGradingOptions": {"enabled": true, "image": "COURSE/fiatlux-grader",
#                              "entrypoint": "/fiatlux/autograder/prairielearn/grade.sh", "timeout": 60}
FROM debian:12-slim
ENV DEBIAN_FRONTEND=noninteractive
COPY . /fiatlux
RUN apt-get update \
 && bash /fiatlux/scripts/install-deps \
 && cmake -S /fiatlux -B /fiatlux/build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFIATLUX_BUILD_TESTS=OFF \
 && cmake --build /fiatlux/build -j"$(nproc)" --target fiatlux \
 && rm -rf /var/lib/apt/lists/* /fiatlux/build/CMakeFiles
# PrairieLearn runs the entrypoint as root with /grade mounted; the grader needs no network.
WORKDIR /grade
CMD ["/fiatlux/autograder/prairielearn/grade.sh"]
